// SPDX-License-Identifier: MIT
// Billet shell slice (Koric, Hibbeler & Thomas 2009, sec. 5 and Figure 6; docs/billet.md): a 2D
// transverse slice of the strand near the mold wall of a square billet with a rounded corner. Units: METRES.
//
// The domain is one octant (octant = 1, the default: y ≥ x, with the diagonal x = y as a mirror plane of any
// orientation, `type = "symmetry"` in the deck) or one quarter (octant = 0: both octants, mirror images about
// the diagonal, whose second symmetry plane y = 0 is a coordinate plane). The octant has about the paper's 7686
// cells at the defaults; the quarter doubles that and turns the diagonal symmetry into a check.
//      y                 mold_side (outer, y = a and x = a, corner radius r)
//      ^   sym_x ┌──────────────────────────╮
//      |         │  top arm   │ corner half  ╲
//      |         └────────────┤               │
//      |          liquid_side  ╲ (pool corner │
//      |                         rounded, W)  │ right arm, mirrored
//      +----------------------------------------> x      sym_y at y = 0
//
// The slice is W thick. Through the thickness the cells are graded geometrically from h_mold at the mold to
// h_liquid at the liquid side; along the mold they are about h_t long. The liquid pool corner is rounded with
// radius W; behind the mold corner the cells fan in towards that arc (2.5 times narrower at the liquid side).
//
// Parameters: a half width (0.06), r corner radius (0.004), W slice thickness (0.02), h_mold (0.25e-3),
// h_liquid (0.6e-3), h_t perimeter cell length (0.4e-3), octant (1: octant, 0: quarter).
// Groups: "strand" (cells); "mold_side" (outer surface), "liquid_side" (inner surface, ferrostatic load),
// "sym_x" (x = 0), "sym_2" (the second symmetry plane: the diagonal x = y of the octant, normal (1, −1), or
// y = 0 of the quarter, normal (0, 1)).
DefineConstant[ a = {0.06, Name "Parameters/a"}, r = {0.004, Name "Parameters/r"},
                W = {0.02, Name "Parameters/W"}, h_mold = {0.25e-3, Name "Parameters/h_mold"},
                h_liquid = {0.6e-3, Name "Parameters/h_liquid"}, h_t = {0.4e-3, Name "Parameters/h_t"},
                octant = {1, Choices {0, 1}, Name "Parameters/octant"} ];

// Geometric grading: W = (h_liquid q − h_mold)/(q − 1) gives q; n cells take the size from h_mold to h_liquid.
q = (W - h_mold) / (W - h_liquid);
nt = Round(1 + Log(h_liquid / h_mold) / Log(q));
c = 1 / Sqrt(2);
xi = a - 2 * W;  // where the straight arms end and the corner patches begin

// Top half (y > x): points.
Point(1) = {0, a, 0};              // outer, on sym_x
Point(2) = {0, a - W, 0};          // inner, on sym_x
Point(3) = {xi, a, 0};             // outer, end of the straight arm
Point(4) = {xi, a - W, 0};         // inner, start of the pool-corner arc
Point(5) = {a - r, a, 0};          // outer, start of the corner arc
Point(6) = {a - r, a - r, 0};      // centre of the corner arc
Point(7) = {a - r + r * c, a - r + r * c, 0};  // outer, on the diagonal
Point(8) = {xi, xi, 0};            // centre of the pool-corner arc (radius W)
Point(9) = {xi + W * c, xi + W * c, 0};        // inner, on the diagonal
// Right half (x > y): mirror images.
Point(11) = {a, 0, 0};
Point(12) = {a - W, 0, 0};
Point(13) = {a, xi, 0};
Point(14) = {a - W, xi, 0};
Point(15) = {a, a - r, 0};

// Through-thickness curves run from the mold to the liquid side (Progression q: small cells at the mold).
Line(1) = {1, 2};
Line(2) = {3, 4};
Line(3) = {7, 9};
Line(4) = {11, 12};
Line(5) = {13, 14};
// Along the perimeter.
Line(10) = {1, 3};           // top arm, outer
Line(11) = {2, 4};           // top arm, inner
Line(12) = {3, 5};           // corner half, outer straight part
Circle(13) = {5, 6, 7};      // corner arc, top half
Circle(14) = {4, 8, 9};      // pool-corner arc, top half
Line(20) = {11, 13};
Line(21) = {12, 14};
Line(22) = {13, 15};
Circle(23) = {15, 6, 7};
Circle(24) = {14, 8, 9};

n_arm = Ceil(xi / h_t) + 1;
n_straight = Ceil((a - r - xi) / h_t);  // the outer straight part of a corner half
n_arc = Ceil(0.25 * Pi * r / h_t);
Transfinite Curve{1, 2, 3, 4, 5} = nt + 1 Using Progression q;
Transfinite Curve{10, 11, 20, 21} = n_arm;
Transfinite Curve{12, 22} = n_straight + 1;
Transfinite Curve{13, 23} = n_arc + 1;
Transfinite Curve{14, 24} = n_straight + n_arc + 1;

// Counter-clockwise loops (positive Jacobians).
Curve Loop(1) = {1, 11, -2, -10};        // top arm
Plane Surface(1) = {1};
Curve Loop(2) = {2, 14, -3, -13, -12};   // top corner half: corners 3, 4, 9, 7
Plane Surface(2) = {2};
If (octant == 0)
  Curve Loop(3) = {-4, 20, 5, -21};        // right arm
  Plane Surface(3) = {3};
  Curve Loop(4) = {-5, 22, 23, 3, -24};    // right corner half: corners 14, 13, 7, 9
  Plane Surface(4) = {4};
EndIf

Transfinite Surface{1};
Transfinite Surface{2} = {3, 4, 9, 7};
Recombine Surface{1, 2};
If (octant == 0)
  Transfinite Surface{3};
  Transfinite Surface{4} = {14, 13, 7, 9};
  Recombine Surface{3, 4};
  Physical Surface("strand") = {1, 2, 3, 4};
  Physical Curve("mold_side") = {10, 12, 13, 20, 22, 23};
  Physical Curve("liquid_side") = {11, 14, 21, 24};
  Physical Curve("sym_x") = {1};
  Physical Curve("sym_2") = {4};
Else
  Physical Surface("strand") = {1, 2};
  Physical Curve("mold_side") = {10, 12, 13};
  Physical Curve("liquid_side") = {11, 14};
  Physical Curve("sym_x") = {1};
  Physical Curve("sym_2") = {3};
EndIf
