// SPDX-License-Identifier: MIT
// The node-to-mold contact law of the implicit step and its consistent tangent: the explicit law of
// mold_contact.hpp (penalty normal force, Coulomb friction by return mapping on an elastic-slip spring of the same
// stiffness) written in the step's increments instead of velocities, plus an optional viscous contact damping.
//
//   normal        f_n = k max(0, −g),  g = (x − Π(x))·n                         (g < 0: penetration)
//   damping       f_d = −c w (g − g_n)/Δt,  c = τ k,  w = 1 for g_n ≤ 0, 1 − g_n/d_c for 0 < g_n < d_c, else 0
//   friction      f_t* = P f_t,n − k P Δs,  P = I − n⊗n,  Δs = Δu − Δu_mold (the slip increment of the step)
//                 f_t = f_t*  if |f_t*| ≤ μ f_n  (stick),  else μ f_n f_t*/|f_t*|  (slip)
//   force         f = (f_n + f_d) n + f_t,   tangent ∂f/∂u
//
// With x = X + u, ∂g/∂u = n, and ∂n/∂u = κ (I_xy − n⊗n) where the closest point is a convex mold vertex
// (κ = 1/|x − v|: there the normal turns with the node, in the x-y plane of the profile; on a segment κ = 0). So
//   ∂(f_n n)/∂u = −k n⊗n                                                (in contact, where κ = 0)
//   ∂(f_d n)/∂u = −(c w/Δt) [n⊗n + (g − g_n) κ (I_xy − n⊗n)]
//   stick: ∂f_t/∂u = −k P;   slip: ∂f_t/∂u = μ t̂ ⊗ ∂f_n/∂u − (μ f_n k/|f_t*|)(I − t̂⊗t̂) P,  t̂ = f_t*/|f_t*|
// (the rotation of f_t,n into the current tangent plane is exact on a segment, where n is constant). The slip
// term makes the tangent unsymmetric: a run with friction uses the LU solver. ABAQUS/Standard's contact damping
// (viscous, normal, fading with the clearance) is the model for f_d; the weight is frozen at the step's start so
// that the damping is linear in u within a step. Damping is not part of the friction limit (μ f_n).
#pragma once
#include <array>

namespace meniscus {

struct ContactPointInput {
  double gap = 0.0;                    ///< g at the iterate, m
  std::array<double, 3> normal{};      ///< unit, towards the strand (z = 0)
  double curvature = 0.0;              ///< κ: 1/|x − v| at a convex vertex, else 0, 1/m
  double gap_start = 0.0;              ///< g_n, m
  std::array<double, 3> slip{};        ///< Δs = Δu − Δu_mold over the step, m
  std::array<double, 3> friction_start{};  ///< f_t,n, N
  double stiffness = 0.0;              ///< k, N/m
  double friction = 0.0;               ///< μ
  double damping = 0.0;                ///< τ, s
  double clearance = 1.0e-4;           ///< d_c, m
  double dt = 0.0;                     ///< s
};

struct ContactPointResponse {
  std::array<double, 3> force{};     ///< on the node, N
  std::array<double, 9> tangent{};   ///< ∂force/∂u, row-major, N/m
  std::array<double, 3> friction{};  ///< f_t at the end of the step, N
  double normal_force = 0.0;         ///< f_n (penalty only), N
  double slip_work = 0.0;            ///< μ f_n |P Δs| when slipping (as the explicit law counts it), J
  bool in_contact = false, slipping = false;
};

ContactPointResponse implicit_contact_point(const ContactPointInput& in);

}  // namespace meniscus
