// SPDX-License-Identifier: MIT
// Mold cross-sections that change with depth Z below the mold top (Koric, Hibbeler & Thomas 2009, §4.6 and §6,
// eqs. 29–31): a mold is a profile in the x-y plane of the strand section, a pure function of Z. The strand slice
// (2D) is at Z = Z_m + V_c t; a 3D node with local time at Z = Z_m + V_c (t − t_in) (eq. 29, local_time.hpp).
// Every form gives, for a strand point X + u at depth Z, the signed gap g (> 0 open), the unit normal n towards
// the strand and the velocity of the mold surface at the closest point, V_c ∂P/∂Z at a fixed point of the
// surface (its parameter: x on a wide face, y on a narrow face, the vertex weights of a polyline). Contact,
// friction and gap heat then act on a surface that moves by this prescribed velocity, as the paper drives its
// molds (displacements gave acceleration spikes).
//
// Funnel (thin-slab mold, quarter section x ≥ 0, y ≥ 0; the paper's Figure 10 family):
//   crown            C(Z)    = C0 · max(0, 1 − Z/L_f)
//   wide face        y_w(x, Z) = d_NF + C(Z) f(x)                       (eq. 30 at x = 0)
//   narrow face      x_n(Z)  = w (1 − τ Z)                              (taper τ: fraction of the width per metre)
//   shape f(x)       1 on [0, x1]; two tangent circular arcs, concave on [x1, x2], convex on [x2, x3], with
//                    horizontal tangents at x1 and x3; 0 on [x3, x_n]. The arcs are circles for the crown at the
//                    reference depth Z_r (the meniscus, where the shell starts, so a mesh drawn with circles fits
//                    the mold exactly); elsewhere they are scaled in y by C(Z)/C(Z_r).
//                    Reverse curve: tan(θ/2) = C_r/(x3 − x1), R1 = (x2 − x1)/sin θ, R2 = (x3 − x2)/sin θ;
//                    f(x2) = (x3 − x2)/(x3 − x1) (½ at the mid-point), slopes equal (tan θ) at x2.
//   velocities       v = (0, V_c ∂y_w/∂Z) = (0, −V_c C0 f(x)/L_f) on the wide face (eq. 31 at x = 0, for Z < L_f),
//                    v = (−V_c τ w, 0) on the narrow face; the corner (x_n, d_NF) is sharp.
//   gap              min of the wide-face gap (foot point on the graph by Newton) and x_n − x (the cavity is the
//                    intersection of the two half-planes near the corner).
// Rectangle (billet): half widths a_x, a_y and corner radius r at Z = 0, shrunk about the axis by the taper,
//   s(Z) = 1 − τ Z,  a(Z) = a s(Z),  r(Z) = r s(Z);  a wall point P moves with v = −V_c τ P / s.
// Profiles (any other mold): polylines P_i^k at depths Z_k (same vertex count), P_i(Z) linear in Z between them and
//   constant outside; v_i = V_c (P_i^{k+1} − P_i^k)/(Z_{k+1} − Z_k).
#pragma once
#include <array>
#include <variant>
#include <vector>

namespace meniscus {

/// The mold at a strand point: what contact and gap heat need.
struct MoldPoint {
  double gap = 0.0;                  ///< m, > 0 open, < 0 penetrating
  std::array<double, 2> normal{};    ///< unit, towards the strand
  std::array<double, 2> velocity{};  ///< mold velocity at the closest point, m/s
  double curvature = 0.0;  ///< 1/|x − v| where the normal turns with x (open, outside a convex vertex), else 0, 1/m
};

/// Parametric funnel mold, quarter section (x ≥ 0, y ≥ 0 with x = 0 and y = 0 the symmetry planes). Metres.
struct FunnelMold {
  double half_width = 0.65;           ///< w: narrow-face position x_n at Z = 0
  double narrow_face_thickness = 0.045;  ///< d_NF: half thickness at the narrow face (and of the flats past x3)
  double crown = 0.025;               ///< C0: crown at the mold top, d_CLT − d_NF
  double funnel_length = 0.85;        ///< L_f: the crown is gone at this depth
  double inner_flat = 0.13;           ///< x1: end of the flat centre region
  double inflection = 0.3025;         ///< x2: where the concave arc meets the convex one
  double outer_flat = 0.475;          ///< x3: start of the flat region next to the narrow face
  double taper = 0.01;                ///< τ: narrow-face taper, fraction of the width per metre
  double reference_depth = 0.1;       ///< Z_r: depth where the arcs are circles (the meniscus level)
};

/// Rectangle with rounded corners, shrinking with the taper about the axis (x = y = 0). Metres.
struct RectangleMold {
  double half_width_x = 0.06;  ///< a_x at Z = 0
  double half_width_y = 0.06;  ///< a_y at Z = 0
  double corner_radius = 0.0;  ///< r at Z = 0
  double taper = 0.0;          ///< τ: fraction of the width lost per metre of depth
};

/// General form: polylines at a few depths, interpolated linearly in depth.
struct ProfileMold {
  std::vector<double> depths;                               ///< Z_k, m, strictly increasing
  std::vector<std::vector<std::array<double, 2>>> points;   ///< P_i^k, m; the same count at every depth
};

/// The depth-dependent forms (monostate: none, the plain polyline of mold_surface.hpp).
using MoldProfile = std::variant<std::monostate, FunnelMold, RectangleMold, ProfileMold>;

// ------------------------------------------------------------------ funnel, pure functions
/// C(Z), m.
double funnel_crown(const FunnelMold& m, double depth);
/// f(x), 1 … 0 (x ≥ 0); f' and f'' in 1/m and 1/m² through the optional outputs.
double funnel_shape(const FunnelMold& m, double x, double* slope = nullptr, double* curvature = nullptr);
/// y_w(x, Z), m.
double funnel_wide_face(const FunnelMold& m, double x, double depth);
/// x_n(Z), m.
double funnel_narrow_face(const FunnelMold& m, double depth);
/// Radii R1 (concave arc) and R2 (convex arc) at the reference depth, m (0 when the crown is 0).
std::array<double, 2> funnel_arc_radii(const FunnelMold& m);

// ------------------------------------------------------------------ rectangle, pure functions
/// Shrink factor s(Z) = 1 − τ Z.
inline double rectangle_scale(const RectangleMold& m, double depth) { return 1.0 - m.taper * depth; }

// ------------------------------------------------------------------ every form
/// The mold at point X + u (reference part and displacement part kept apart, as the gap needs the last bits of
/// u) at depth Z; the mold moves down at casting_speed V_c relative to the strand (its velocities are V_c ∂P/∂Z).
/// `side`: +1 or −1, the orientation of a ProfileMold polyline (strand on the left of its walking direction when
/// +1; see profile_side); ignored by the other forms.
MoldPoint mold_point(const FunnelMold& m, double X, double Y, double ux, double uy, double depth, double casting_speed);
MoldPoint mold_point(const RectangleMold& m, double X, double Y, double ux, double uy, double depth,
                     double casting_speed);
MoldPoint mold_point(const ProfileMold& m, double X, double Y, double ux, double uy, double depth, double casting_speed,
                     double side);

/// The vertices of a ProfileMold at depth Z.
std::vector<std::array<double, 2>> profile_at(const ProfileMold& m, double depth);
/// +1 when `strand` (a point inside the cavity) lies on the left of the first profile's walking direction, else −1.
double profile_side(const ProfileMold& m, std::array<double, 2> strand);

}  // namespace meniscus
