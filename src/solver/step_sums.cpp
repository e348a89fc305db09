// SPDX-License-Identifier: MIT
#include "meniscus/solver/step_sums.hpp"

namespace meniscus {

void GlobalSums::reduce(std::size_t exact_count, std::span<double> diagnostics) {
  // One rank: the exact sums are complete and the diagnostics are the totals.
  if (comm_.size() == 1) return;
  terms_.resize(exact_count + diagnostics.size());
  for (std::size_t k = 0; k < diagnostics.size(); ++k) {
    terms_[exact_count + k] = ExactSum{};
    terms_[exact_count + k].add(diagnostics[k]);
  }
  comm_.sum(terms_, digits_);
  for (std::size_t k = 0; k < diagnostics.size(); ++k) diagnostics[k] = terms_[exact_count + k].value();
}

void GlobalSums::reduce_step(const Model& m, const MechanicsSums& local, double kinetic, double enthalpy,
                             double boundary_heat, StepTotals& out) {
  const std::size_t nt = m.ties.size();
  const bool gps = m.out_of_plane.active;
  const std::size_t first_tie = gps ? 2 : 0, first_diagnostic = first_tie + nt;
  terms_.assign(first_diagnostic, ExactSum{});
  if (gps) terms_[0] = local.gps_force_terms, terms_[1] = local.gps_stiffness_terms;
  for (std::size_t k = 0; k < nt; ++k) {
    const Tie& t = m.ties[k];
    for (int node : t.nodes)
      if (m.node_owned[node]) terms_[first_tie + k].add(node3(m.f, node)[t.component]);
  }
  enum Diagnostic { strain, hourglass, dissipation, failed, kinetic_energy, stored, boundary, count };
  double d[count];
  d[strain] = local.strain_energy, d[hourglass] = local.hourglass_energy, d[dissipation] = local.dissipation;
  d[failed] = local.failed ? 1.0 : 0.0;
  d[kinetic_energy] = kinetic, d[stored] = enthalpy, d[boundary] = boundary_heat;
  reduce(first_diagnostic, d);
  out.strain_energy = d[strain], out.hourglass_energy = d[hourglass], out.dissipation = d[dissipation];
  out.any_failed = d[failed] > 0.0;
  out.kinetic_energy = d[kinetic_energy], out.stored_enthalpy = d[stored], out.boundary_heat = d[boundary];
  if (gps) out.out_of_plane_force = terms_[0].value(), out.out_of_plane_stiffness = terms_[1].value();
  out.tie_force.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) out.tie_force[k] = terms_[first_tie + k].value();
}

void GlobalSums::reduce_masses(const Model& m, std::span<const std::int32_t> owned_nodes, MassTotals& out) {
  // Each tie's mass, then the physical and the scaled totals: all exact (the added-mass ratio steers the
  // automatic step, which must not depend on the rank count).
  const std::size_t nt = m.ties.size();
  terms_.assign(nt + 2, ExactSum{});
  for (std::size_t k = 0; k < nt; ++k)
    for (int node : m.ties[k].nodes)
      if (m.node_owned[node]) terms_[k].add(m.mass[node]);
  for (int i : owned_nodes) terms_[nt].add(m.mass_physical[i]), terms_[nt + 1].add(m.mass[i]);
  reduce(nt + 2, {});
  out.tie_mass.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) out.tie_mass[k] = terms_[k].value();
  out.physical = terms_[nt].value(), out.scaled = terms_[nt + 1].value();
}

}  // namespace meniscus
