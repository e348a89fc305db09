// SPDX-License-Identifier: MIT
// Weiner–Boley solidifying slab in 3D: the 2D strip of weiner_boley_2d.geo extruded one cell h in z (hex8).
// Units: METRES.
//
// Parameters: h (cell size, m, default 0.1 mm), L (strip length, m, default 30 mm).
// Groups: "slab" (cells), "chill" (x = 0), "liquid_side" (x = L), "bottom" (y = 0), "top" (y = h),
//         "back" (z = 0), "front" (z = h).
DefineConstant[ h = {1e-4, Name "Parameters/h"}, L = {0.03, Name "Parameters/L"} ];

nx = Round(L / h);
Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, h, 0};
Point(4) = {0, h, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = nx + 1;
Transfinite Curve{2, 4} = 2;
Transfinite Surface{1};
Recombine Surface{1};

// out[0] = the far face (z = h), out[1] = the volume, out[2..5] = the faces swept by curves 1..4.
out[] = Extrude {0, 0, h} { Surface{1}; Layers{1}; Recombine; };

Physical Volume("slab") = {out[1]};
Physical Surface("chill") = {out[5]};
Physical Surface("liquid_side") = {out[3]};
Physical Surface("bottom") = {out[2]};
Physical Surface("top") = {out[4]};
Physical Surface("back") = {1};
Physical Surface("front") = {out[0]};
