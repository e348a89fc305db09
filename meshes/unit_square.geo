// SPDX-License-Identifier: MIT
// Unit square [0, L]² of n × n square quad4 cells, for patch tests and verification. Units: METRES.
//
// Parameters: L (side, m, default 1), n (cells per side, default 4).
// Groups: "body" (cells), "xmin", "xmax", "ymin", "ymax" (edges).
DefineConstant[ L = {1.0, Name "Parameters/L"}, n = {4, Name "Parameters/n"} ];

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, L, 0};
Point(4) = {0, L, 0};
Line(1) = {1, 2};  // ymin
Line(2) = {2, 3};  // xmax
Line(3) = {3, 4};  // ymax
Line(4) = {4, 1};  // xmin
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = n + 1;
Transfinite Surface{1};
Recombine Surface{1};

Physical Surface("body") = {1};
Physical Curve("xmin") = {4};
Physical Curve("xmax") = {2};
Physical Curve("ymin") = {1};
Physical Curve("ymax") = {3};
