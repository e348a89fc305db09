// SPDX-License-Identifier: MIT
// Small-strain explicit mechanics of one block: strain → material update → internal force (paper eqs. 20–24).
//
//   ε = sym(Σ_a u_a ⊗ b_a) (+ ε_zz = e_z in generalized plane strain),  σ = material(ε, T, Δt),
//   f_a −= Σ_q w_q σ b_a,  plus Flanagan–Belytschko hourglass forces f_a −= k_hg Σ_k γ_k (γ_k · u),
//   plus linear bulk viscosity σ_v = b₁ ρ c_d L tr(ε̇) I (ABAQUS-style, damps volumetric ringing).
// The stable step of every cell comes from Irons' element bound with the tangent moduli just returned by the
// material (see element_geometry.hpp), reduced for the bulk-viscosity damping ξ = b₁: Δt = (2/ω)(√(1+ξ²) − ξ).
// Cells whose every node is above the liquidus do no mechanics work when `skip_liquid` is set: their state is
// reset stress-free at the current strain, so material is born stress-free when it solidifies (the same thing
// the near-zero-strength liquid model converges to), and they add no stiffness, force or step limit.
#pragma once

#include "meniscus/core/exact_sum.hpp"
#include "meniscus/material/material_point.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/model/nodal_sink.hpp"
#include "meniscus/model/stable_step.hpp"

namespace meniscus {

struct MechanicsSums {
  double strain_energy = 0.0;     ///< Σ ½ σ:D⁻¹:σ V, J
  double hourglass_energy = 0.0;  ///< Σ ½ k_hg q², J
  double dissipation = 0.0;       ///< inelastic work of this step, J
  double gps_force = 0.0;         ///< −Σ σ_zz w (net out-of-plane force), after the reduction across ranks
  double gps_stiffness = 0.0;     ///< Σ (λ+2μ) w, after the reduction
  /// This rank's terms of the two, summed exactly (exact_sum.hpp) so that the totals do not depend on the
  /// partition: they feed back into every stress through the out-of-plane strain.
  ExactSum gps_force_terms, gps_stiffness_terms;
  StableStep stable;              ///< mechanical limit, s
  int max_iterations = 0;
  // First local-Newton failure, if any.
  bool failed = false;
  int failed_block = -1, failed_cell = -1, failed_point = -1;
  PointInput failed_input;
};

/// Updates every block's cells of `subset` at the current u, T (t_{n+1}) and deposits each cell's −f_int at its
/// nodes (model.dim components) through `forces`, in cell order. The boundary and interior passes together do
/// what one `all` pass does, `sums` running on across them.
void compute_internal_forces(Model& model, const NodalSink& forces, double dt, double bulk_viscosity,
                             MechanicsSums& sums, CellSubset subset = CellSubset::all);
/// The same for every cell, added straight into model.f (one rank; the caller zeroes model.f).
void compute_internal_forces(Model& model, double dt, double bulk_viscosity, MechanicsSums& sums);

/// Sets every material point stress-free at the current displacement and temperature (used at t = 0).
void make_all_stress_free(Model& model);

/// Swaps old/new material states (once per step, after a successful update).
void commit_material_states(Model& model);

/// Writes the equivalent plastic strain and active law (cell values: mean / last point) for output.
void gather_point_outputs(const Model& model, std::vector<double>& eqps, std::vector<double>& active_law);

}  // namespace meniscus
