// SPDX-License-Identifier: MIT
// The quasi-static equilibrium of one implicit step on the whole model (paper eqs. 8–11, 14), with every
// constraint of the explicit method:
//
//   r(x) = f_int(u(x), T^{n+1}) − f_p(t_{n+1}) − f_c(u(x)) = 0   at the free equations,   K = ∂r/∂x
//
// x are the equations: one per node and component, the components of a tie merged into the tie's first node's
// equation (equal displacement, exactly: no penalty), and the components of a node on a skew mirror plane taken
// in a local basis whose first rows are the planes' normals (then the node's constrained axes, then the
// in-plane directions), so that the mirror condition u·n = 0 is a prescribed zero — the "local transform" of
// implicit codes (ABAQUS *TRANSFORM). It is exact like the explicit projection, keeps K symmetric and adds no
// penalty to its conditioning. Generalized plane strain adds e_z, last. Pressures are dead loads (reference
// normals, as the explicit). Contact adds the penalty, friction and damping forces of contact/implicit_contact.hpp
// and their tangents.
//
// Prescribed equations (kinematic conditions at t_{n+1}, skew normals, ties that follow a condition) hold their
// values in x; equations without any stiffness (the nodes of liquid cells the mechanics skips, the unused
// equations of tied nodes, e_z while everything is liquid) are held where they are, as the explicit leaves them.
//
// Stabilization: a solid part that no condition holds (the Weiner–Boley shell floats in x on its skipped liquid)
// has rigid-body modes, and K is singular. The explicit method leaves such a part where its inertia keeps it; the
// quasi-static step gets a spring s_e (x_e − x_e^n) on every free equation instead, s_e = ε K_ee at the step's
// first assembly (ε = time.stabilization), pulling towards the step's start. It changes a loaded equation's force
// by ε K_ee Δx_e — a relative 1e-8 of its own stiffness by default — and bounds a floating mode's drift per step
// by the residual's round-off over ε K_ee (docs/implicit.md, "The implicit step"). The springs must not carry a
// load: a converged step whose springs hold more than the equilibrium tolerance has no solution without them
// (a load past the limit load), and the stepper treats it as not converged.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"
#include "meniscus/implicit/sparse_matrix.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

struct EquilibriumSystem {
  MechanicsDofs dofs;                    ///< with the tie and rotation maps
  SparseMatrix K;                        ///< the pattern of the cells (contact nodes add within it)
  std::vector<std::uint8_t> prescribed;  ///< per equation: by a kinematic condition or a skew plane
  std::vector<std::uint8_t> fixed;       ///< prescribed, or held for want of stiffness (set by the assembly)
  std::vector<double> u;                 ///< the iterate's global displacements, 3 per node
  std::vector<double> magnitude;         ///< Σ |element forces| per equation (the force scale)
  std::vector<double> diagonal;          ///< K's diagonal before elimination
  std::vector<double> contact_tangent;   ///< ∂f_c/∂u, 9 per contact node, every contact in turn
  bool symmetric = true;                 ///< false with friction (the slip tangent): LU instead of Cholesky
  double stabilization = 0.0;            ///< ε of the springs that hold floating parts
  std::vector<double> x_start;           ///< the equations at the step's start (the springs' anchors)
  std::vector<double> spring;            ///< s_e, set by the step's first assembly with a tangent
  bool springs_set = false;              ///< false: the next assembly with a tangent sets the springs
};

EquilibriumSystem make_equilibrium_system(const Model& model, std::span<const MoldContact> contacts,
                                          double stabilization = 0.0);

/// The start of a step: x_start from model.u (the springs' anchors) and the springs to be set again.
void start_equilibrium_step(const Model& model, EquilibriumSystem& system);

/// The first iterate of a step dt: x = R (u^n + Δt v) node by node, with the skew normals at zero and e_z
/// extrapolated the same way. model.v must hold the velocities of the last step with the step's prescribed
/// ones (apply_kinematic_bcs), so that the prescribed equations get their values at t_{n+1}.
void predict_equilibrium(const Model& model, const EquilibriumSystem& system, double dt, std::span<double> x);

/// The global displacements of x (3 per node): u = Rᵀ x at rotated nodes, the tie's value at tied ones.
void expand_displacements(const EquilibriumSystem& system, std::span<const double> x, std::span<double> u);

struct EquilibriumAssembly {
  MechanicsAssembly material;  ///< the material update (local Newton failures)
  double scale = 0.0;          ///< the force scale: max over equations of Σ |element forces| + |loads|, N
  double spring_force = 0.0;   ///< max |s_e (x_e − x_e^n)|: what the stabilizing springs carry, N
};

/// r(x) at t_new for a step dt (model.u and the contacts hold the step's start), and with `tangent` K(x) and the
/// held equations. Uses model.f as the load scratch. The residual of fixed equations is their reaction.
EquilibriumAssembly assemble_equilibrium(Model& model, std::span<MoldContact> contacts, EquilibriumSystem& system,
                                         std::span<const double> x, double t_new, double dt, std::span<double> r,
                                         bool tangent);

}  // namespace meniscus
