// SPDX-License-Identifier: MIT
// The quasi-static mechanics of the implicit step on the whole model: material update at every point, the
// global residual r(u) = f_int(u) − f_ext and the tangent K = ∂r/∂u (paper eqs. 8–11, 14).
//
//   r = Σ_e A_e (Σ_q w_q B_qᵀ σ_q + hourglass),   K = Σ_e A_e (Σ_q w_q B_qᵀ D_q B_q + hourglass)
// with σ_q, D_q from the material update and its consistent tangent (material/tangent.hpp) at the current iterate,
// always from the step's start state (old_state → new_state, as the explicit kernel does), so that r and K are
// functions of u alone within a step. The element parts are element/element_stiffness.hpp; cells whose every
// node is above the liquidus are skipped when the block says so, exactly as the explicit kernel skips them (they
// are reset stress-free and add nothing). f_int equals minus the explicit internal force for the same state
// without bulk viscosity (tests/implicit/test_mechanics_implicit.cpp).
//
// DOFs: node n, component i < dim → n·dim + i; with generalized plane strain one more, e_z, last. An equation
// map (implicit/equilibrium.hpp) may merge the DOFs of a tie into one equation and express the DOFs of a node on a
// skew mirror plane in a local basis (rows of R: local = R · global); the element residual and stiffness of such
// a node are rotated the same way (r_local = R r, K_local = R K Rᵀ), so the element loop sees only equations.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "meniscus/implicit/sparse_matrix.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

struct MechanicsDofs {
  int dim = 2;
  int nodes = 0;
  bool gps = false;  ///< some 2-D block is in generalized plane strain: e_z is a DOF
  std::vector<std::int32_t> equation;  ///< [node·dim + i] → its equation (empty: node·dim + i); ties share one
  std::vector<std::int32_t> rotation;  ///< per node: index into `rotations`, −1 on the global axes (empty: none)
  std::vector<std::array<double, 9>> rotations;  ///< R row-major (3×3; the leading dim×dim block is used)
  int size() const { return nodes * dim + (gps ? 1 : 0); }
  int ez() const { return nodes * dim; }
  int dof(int node, int component) const {
    const int d = node * dim + component;
    return equation.empty() ? d : equation[static_cast<std::size_t>(d)];
  }
  /// R of a node, or nullptr on the global axes.
  const double* rotation_of(int node) const {
    if (rotation.empty() || rotation[static_cast<std::size_t>(node)] < 0) return nullptr;
    return rotations[static_cast<std::size_t>(rotation[static_cast<std::size_t>(node)])].data();
  }
};

MechanicsDofs mechanics_dofs(const Model& model);

/// The pattern of K over every block's cells (e_z couples with every DOF of a GPS block).
SparseMatrix mechanics_matrix(const Model& model, const MechanicsDofs& dofs);

struct MechanicsAssembly {
  bool converged = true;  ///< every local Newton converged
  int failed_block = -1, failed_cell = -1, failed_point = -1;
  int max_iterations = 0;  ///< local Newton iterations, largest over the points
  double dissipation = 0.0;  ///< inelastic work of the step so far, J
};

/// At the displacements u (Model::u's layout, 3 per node, global axes), e_z and model.T, for a step dt: updates
/// every block's material points from old_state into new_state, sets residual (size dofs.size()) to f_int and,
/// when K is given, sets K to the tangent. Prescribed DOFs are left to the caller (SparseMatrix::eliminate).
/// With `magnitude` (size dofs.size()), also sets it to Σ_e |r_e| per equation (the force scale of a
/// convergence test).
MechanicsAssembly assemble_mechanics(Model& model, const MechanicsDofs& dofs, std::span<const double> u, double ez,
                                     double dt, std::span<double> residual, SparseMatrix* K,
                                     std::span<double> magnitude = {});

}  // namespace meniscus
