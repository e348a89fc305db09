// SPDX-License-Identifier: MIT
// Weiner–Boley solidifying slab (Koric, Hibbeler & Thomas 2009, sec. 5): a 1D strip of square quad4 cells.
// x ∈ [0, L] runs from the chilled surface into the liquid, y ∈ [0, h] is one cell thick. Units: METRES.
//
// Parameters (override with MeshOptions::parameters / the deck's [mesh.parameters]):
//   h  cell size and strip thickness, m (default 0.1 mm)
//   L  strip length, m                 (default 30 mm)
// Groups: "slab" (cells), "chill" (x = 0), "liquid_side" (x = L), "bottom" (y = 0), "top" (y = h).
DefineConstant[ h = {1e-4, Name "Parameters/h"}, L = {0.03, Name "Parameters/L"} ];

nx = Round(L / h);  // square cells: the length is rounded to a whole number of cells
Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, h, 0};
Point(4) = {0, h, 0};
Line(1) = {1, 2};  // bottom, y = 0
Line(2) = {2, 3};  // liquid side, x = L
Line(3) = {3, 4};  // top, y = h
Line(4) = {4, 1};  // chill, x = 0
Curve Loop(1) = {1, 2, 3, 4};  // counter-clockwise: quads come out with positive Jacobians
Plane Surface(1) = {1};

Transfinite Curve{1, 3} = nx + 1;
Transfinite Curve{2, 4} = 2;
Transfinite Surface{1};
Recombine Surface{1};

Physical Surface("slab") = {1};
Physical Curve("chill") = {4};
Physical Curve("liquid_side") = {2};
Physical Curve("bottom") = {1};
Physical Curve("top") = {3};
