// SPDX-License-Identifier: MIT
// Funnel-mold shell slice (Koric, Hibbeler & Thomas 2009, §6.1, Figures 10–11): the L-shaped quarter of a thin
// slab's section at the meniscus, t thick, lying against the funnel mold of the [contact.funnel] deck form
// (contact/mold_profile.hpp). Units: METRES.
//
// The mold at the meniscus depth Z_m: wide face y = d + C f(x) with the crown C = C0 (1 − Z_m/L_f): flat to x1,
// a concave circular arc to x2, a convex one to x3 (tangent at x2, horizontal at x1 and x3), flat to the narrow
// face x_n = w (1 − taper Z_m), a sharp corner, and the narrow face down to the y = 0 mirror plane. The slice's
// inner (liquid-side) boundary is the outer one offset by t along the normal (concentric arcs), so every cell row
// follows the mold. Its parameters must equal the deck's [contact.funnel] values (meniscus_level = Z_m); a mold
// that would start inside the slice is refused when the deck is checked.
//
//      y   sym_x
//      ^   ┌── centre flat ──╮ concave ╭── convex ──╮── outer flat ───┐ corner (x_n, d)
//      |   │                  ╲ arc    ╱   arc       ╲                 │
//      |   └──────────────────────────────────────────────────┐        │ narrow
//      |            liquid_side (t below the mold)           └────┐   │ face
//      |                                                           │   │
//      +----------------------------------------------------------------> x      sym_y at y = 0
//
// Cells: nt through the thickness, graded geometrically from h_mold at the mold to h_liquid at the liquid side;
// about h_t along the perimeter. The defaults (h_mold = 0.3 mm, h_liquid = 1.5 mm, h_t = 0.5 mm) give the paper's
// size, 29 172 cells against its 29 169; h_mold = 0.15e-3, h_liquid = 0.8e-3, h_t = 0.26e-3 its refined 109 224
// (109 440 here).
// Parameters: w (0.65), d (0.045), C0 (0.025), Lf (0.85), x1 (0.13), x2 (0.3025), x3 (0.475), taper (0.01),
// Zm (0.1), t (0.017), h_mold, h_liquid, h_t. Needs C0 > 0 and Zm < Lf (a crown at the meniscus).
// Groups: "strand" (cells); "mold_side" (outer surface: wide face, corner, narrow face), "liquid_side" (inner
// surface, ferrostatic load), "sym_x" (x = 0), "sym_y" (y = 0).
DefineConstant[ w = {0.65, Name "Parameters/w"}, d = {0.045, Name "Parameters/d"},
                C0 = {0.025, Name "Parameters/C0"}, Lf = {0.85, Name "Parameters/Lf"},
                x1 = {0.13, Name "Parameters/x1"}, x2 = {0.3025, Name "Parameters/x2"},
                x3 = {0.475, Name "Parameters/x3"}, taper = {0.01, Name "Parameters/taper"},
                Zm = {0.1, Name "Parameters/Zm"}, t = {0.017, Name "Parameters/t"},
                h_mold = {0.3e-3, Name "Parameters/h_mold"}, h_liquid = {1.5e-3, Name "Parameters/h_liquid"},
                h_t = {0.5e-3, Name "Parameters/h_t"} ];

C = C0 * (1 - Zm / Lf);     // crown at the meniscus
xn = w * (1 - taper * Zm);  // narrow face at the meniscus
If (C <= 0 || xn - t <= x3 || d - t <= 0)
  Error("funnel_2d.geo: needs a crown at the meniscus, x3 < x_n - t and t < d");
EndIf
th = 2 * Atan(C / (x3 - x1));  // tangent angle where the arcs meet
R1 = (x2 - x1) / Sin(th);      // concave arc
R2 = (x3 - x2) / Sin(th);      // convex arc

// Geometric grading: t = (h_liquid q − h_mold)/(q − 1) gives q; nt cells take the size from h_mold to h_liquid.
q = (t - h_mold) / (t - h_liquid);
nt = Round(1 + Log(h_liquid / h_mold) / Log(q));

// Outer (mold side) points O*, inner (liquid side) points I*, arc centres K*.
Point(1) = {0, d + C, 0};                        // O0, on sym_x
Point(2) = {x1, d + C, 0};                       // O1
Point(3) = {x2, d + C - R1 * (1 - Cos(th)), 0};  // O2
Point(4) = {x3, d, 0};                           // O3
Point(5) = {xn - t, d, 0};                       // O4
Point(6) = {xn, d, 0};                           // O5, the corner
Point(7) = {xn, d - t, 0};                       // O6
Point(8) = {xn, 0, 0};                           // O7, on sym_y
Point(11) = {0, d + C - t, 0};                   // I0
Point(12) = {x1, d + C - t, 0};                  // I1
Point(13) = {x2 - t * Sin(th), d + C - R1 * (1 - Cos(th)) - t * Cos(th), 0};  // I2
Point(14) = {x3, d - t, 0};                      // I3
Point(15) = {xn - t, d - t, 0};                  // I4, the inner corner
Point(18) = {xn - t, 0, 0};                      // I7, on sym_y
Point(21) = {x1, d + C - R1, 0};                 // K1, centre of the concave arc
Point(22) = {x3, d + R2, 0};                     // K2, centre of the convex arc

// Through the thickness, from the mold (Progression q: small cells there).
Line(1) = {1, 11};
Line(2) = {2, 12};
Line(3) = {3, 13};
Line(4) = {4, 14};
Line(5) = {5, 15};
Line(6) = {6, 7};    // corner block, outer narrow face: rows of the wide arm
Line(7) = {7, 15};
Line(8) = {8, 18};
Line(9) = {6, 5};    // corner block, outer wide face: columns of the narrow arm
// Along the perimeter.
Line(21) = {1, 2};
Circle(22) = {2, 21, 3};
Circle(23) = {3, 22, 4};
Line(24) = {4, 5};
Line(26) = {7, 8};
Line(31) = {11, 12};
Circle(32) = {12, 21, 13};
Circle(33) = {13, 22, 14};
Line(34) = {14, 15};
Line(36) = {15, 18};

n1 = Ceil(x1 / h_t);
n2 = Ceil(R1 * th / h_t);
n3 = Ceil(R2 * th / h_t);
n4 = Ceil((xn - t - x3) / h_t);
n6 = Ceil((d - t) / h_t);
Transfinite Curve{1, 2, 3, 4, 5, 6, 7, 8, 9} = nt + 1 Using Progression q;
Transfinite Curve{21, 31} = n1 + 1;
Transfinite Curve{22, 32} = n2 + 1;
Transfinite Curve{23, 33} = n3 + 1;
Transfinite Curve{24, 34} = n4 + 1;
Transfinite Curve{26, 36} = n6 + 1;

// Counter-clockwise loops (positive Jacobians): down at the mold end, along the liquid side, up, back along the mold.
Curve Loop(1) = {1, 31, -2, -21};
Curve Loop(2) = {2, 32, -3, -22};
Curve Loop(3) = {3, 33, -4, -23};
Curve Loop(4) = {4, 34, -5, -24};
Curve Loop(5) = {5, -7, -6, 9};      // corner block: O4, I4, O6, O5
Curve Loop(6) = {36, -8, -26, 7};    // narrow arm: I4, I7, O7, O6
For s In {1:6}
  Plane Surface(s) = {s};
  Transfinite Surface{s};
EndFor
Recombine Surface{1:6};

Physical Surface("strand") = {1:6};
Physical Curve("mold_side") = {21, 22, 23, 24, 9, 6, 26};
Physical Curve("liquid_side") = {31, 32, 33, 34, 36};
Physical Curve("sym_x") = {1};
Physical Curve("sym_y") = {8};
