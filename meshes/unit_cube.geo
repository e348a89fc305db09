// SPDX-License-Identifier: MIT
// Unit cube [0, L]³ of n × n × n hex8 cells, for patch tests and verification. Units: METRES.
//
// Parameters: L (side, m, default 1), n (cells per side, default 4).
// Groups: "body" (cells), "xmin", "xmax", "ymin", "ymax", "zmin", "zmax" (faces).
DefineConstant[ L = {1.0, Name "Parameters/L"}, n = {4, Name "Parameters/n"} ];

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, L, 0};
Point(4) = {0, L, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = n + 1;
Transfinite Surface{1};
Recombine Surface{1};

// out[0] = the face z = L, out[1] = the volume, out[2..5] = the faces swept by curves 1..4.
out[] = Extrude {0, 0, L} { Surface{1}; Layers{n}; Recombine; };

Physical Volume("body") = {out[1]};
Physical Surface("xmin") = {out[5]};
Physical Surface("xmax") = {out[3]};
Physical Surface("ymin") = {out[2]};
Physical Surface("ymax") = {out[4]};
Physical Surface("zmin") = {1};
Physical Surface("zmax") = {out[0]};
