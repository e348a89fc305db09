// SPDX-License-Identifier: MIT
// The global sums of a step, in the step's single SUM reduction across ranks.
//
// Those that feed back into the solution — the out-of-plane force and stiffness of generalized plane strain, and
// each tie's force and mass — are summed exactly (core/exact_sum.hpp), so they have the same bits on any rank
// count. The diagnostics — energies, the heat balance, the failure flag — ride in the same message as this rank's
// partial sums; on one rank they are the plain local sums.
#pragma once
#include <cstdint>
#include <vector>

#include "meniscus/core/exact_sum.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// One step's totals over every rank.
struct StepTotals {
  // Exact: they enter the accelerations.
  double out_of_plane_force = 0.0;      ///< −Σ σ_zz w, N/m (generalized plane strain)
  double out_of_plane_stiffness = 0.0;  ///< Σ (λ+2μ) w, N/m
  std::vector<double> tie_force;        ///< per tie, Σ f of its component over its nodes, N
  // Diagnostics.
  double strain_energy = 0.0;     ///< J (per metre of depth in 2D)
  double hourglass_energy = 0.0;  ///< J
  double dissipation = 0.0;       ///< inelastic work of the step, J
  double kinetic_energy = 0.0;    ///< ½ Σ m v² at n+½ of the nodes, J
  double stored_enthalpy = 0.0;   ///< Σ C H, J
  double boundary_heat = 0.0;     ///< heat that entered in the step, J
  bool any_failed = false;        ///< some rank's local Newton did not converge
};

/// The mass totals after a mass-scaling pass.
struct MassTotals {
  std::vector<double> tie_mass;  ///< per tie, Σ m over its nodes (exact), kg
  double physical = 0.0, scaled = 0.0;  ///< Σ of the physical and the scaled nodal masses (exact), kg
};

/// The reductions, with their message scratch kept between steps (no allocation in the step).
class GlobalSums {
 public:
  explicit GlobalSums(const Communicator& comm) : comm_(comm) {}

  /// The step's totals from this rank's mechanics sums, kinetic energy, stored enthalpy and boundary heat.
  void reduce_step(const Model& model, const MechanicsSums& local, double kinetic, double enthalpy,
                   double boundary_heat, StepTotals& out);
  /// Every tie's mass and the physical and scaled mass totals at the current nodal masses.
  void reduce_masses(const Model& model, std::span<const std::int32_t> owned_nodes, MassTotals& out);

 private:
  /// terms_[0, exact_count) summed exactly in place across ranks, and the diagnostics (this rank's partial sums
  /// in, totals out) in the same message. Nothing to do on one rank.
  void reduce(std::size_t exact_count, std::span<double> diagnostics);

  Communicator comm_;
  std::vector<ExactSum> terms_;
  std::vector<std::int64_t> digits_;
};

}  // namespace meniscus
