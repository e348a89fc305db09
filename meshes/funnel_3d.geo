// SPDX-License-Identifier: MIT
// Funnel-mold shell in 3D (Koric, Hibbeler & Thomas 2009, §6.2, Figure 16): the L-shaped slice of funnel_2d.geo
// extruded ell along z, the casting direction, in nz layers of hex8. Units: METRES.
//
// z = 0 is the trailing section (at the mold top at t = 0), z = ell the leading one (at the meniscus at t = 0):
// with the deck's local time (leading_edge = ell) a node at z reaches the meniscus at t_in = (ell − z)/V_c. The
// same mesh with ell = 2 mm and nz = 1 is the paper's 2D model, one layer of hexes with tied faces.
// Parameters: those of funnel_2d.geo (w, d, C0, Lf, x1, x2, x3, taper, Zm, t, h_mold, h_liquid, h_t), and ell (0.1),
// nz (25).
// Groups: "strand" (cells); "mold_side", "liquid_side", "sym_x" (x = 0), "sym_y" (y = 0) as in 2D, extruded;
// "trailing" (z = 0) and "leading" (z = ell), the free, adiabatic ends.
DefineConstant[ ell = {0.1, Name "Parameters/ell"}, nz = {25, Name "Parameters/nz"} ];

Include "funnel_2d.geo";
Delete Physicals;

// Per surface s (1..6): out[6(s−1)] its copy at z = ell, out[6(s−1) + 1] the volume, out[6(s−1) + 2 + k] the face
// swept by curve k of its loop (funnel_2d.geo, "Curve Loop").
out[] = Extrude {0, 0, ell} { Surface{1:6}; Layers{nz}; Recombine; };

Physical Volume("strand") = {out[1], out[7], out[13], out[19], out[25], out[31]};
Physical Surface("mold_side") = {out[5], out[11], out[17], out[23], out[28], out[29], out[34]};
Physical Surface("liquid_side") = {out[3], out[9], out[15], out[21], out[32]};
Physical Surface("sym_x") = {out[2]};
Physical Surface("sym_y") = {out[33]};
Physical Surface("trailing") = {1:6};
Physical Surface("leading") = {out[0], out[6], out[12], out[18], out[24], out[30]};
