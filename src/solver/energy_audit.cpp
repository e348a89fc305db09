// SPDX-License-Identifier: MIT
#include "meniscus/solver/energy_audit.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

EnergyAlarm record_step(EnergyAudit& e, const StepTotals& t, double out_of_plane_kinetic, double enthalpy0,
                        long steps, double time, int window, double& ke_checkpoint) {
  double ke = t.kinetic_energy;
  ke += out_of_plane_kinetic;
  e.kinetic = ke;
  e.strain = t.strain_energy;
  e.hourglass = t.hourglass_energy;
  e.plastic_work += t.dissipation;
  e.boundary_heat += t.boundary_heat;
  e.stored_enthalpy_change = t.stored_enthalpy - enthalpy0;
  if (!std::isfinite(ke) || !std::isfinite(t.strain_energy)) return EnergyAlarm::non_finite;
  if ((steps & 255) == 0) {
    const double bound = e.strain + e.plastic_work + e.hourglass;
    if (ke > 1e6 * ke_checkpoint && ke > bound && ke_checkpoint > 0.0) return EnergyAlarm::runaway;
    ke_checkpoint = ke;
  }
  e.window_stored += e.strain + e.plastic_work;
  e.window_full = ++e.window_steps >= window;
  e.added_mass.offer(e.added_mass_ratio, time, steps);
  return EnergyAlarm::none;
}

ExactSum mean_motion_kinetic(std::span<const double> mass, std::span<const double> u, std::span<const double> u0,
                             std::span<const std::int32_t> nodes, double duration,
                             std::span<const double> reference) {
  ExactSum sum;
  if (!(duration > 0.0)) return sum;
  const double half_rate2 = 0.5 / (duration * duration);
  for (const std::int32_t i : nodes) {
    const std::size_t k = static_cast<std::size_t>(i) * 3;
    double d[3] = {u[k] - u0[k], u[k + 1] - u0[k + 1], u[k + 2] - u0[k + 2]};
    if (!reference.empty())
      for (int c = 0; c < 3; ++c) d[c] -= reference[k + static_cast<std::size_t>(c)] * duration;
    sum.add(half_rate2 * mass[static_cast<std::size_t>(i)] * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  }
  return sum;
}

bool any_solid_cell(const Model& m) {
  for (const Block& b : m.blocks) {
    const double solidus = m.thermal_materials[static_cast<std::size_t>(b.thermal_material)].solidus;
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.num_cells(); ++c) {
      bool solid = true;
      for (int k = 0; k < n && solid; ++k) solid = m.T[static_cast<std::size_t>(b.cells_to_nodes[c * n + k])] <= solidus;
      if (solid) return true;
    }
  }
  return false;
}

void close_window(EnergyAudit& e, double mean_kinetic, bool shell, double time, long steps) {
  const double stored = e.window_steps > 0 ? e.window_stored / e.window_steps : 0.0;
  e.steering_ratio = stored > 0.0 ? mean_kinetic / stored : 0.0;
  e.ke_se_ratio = shell ? e.steering_ratio : 0.0;
  e.shell = shell;
  e.ke_se.offer(e.ke_se_ratio, time, steps);
  e.window_stored = 0.0;
  e.window_steps = 0;
  e.window_full = false;
}

AuditVerdict judge(const EnergyAudit& e, double ke_se_limit, double added_mass_limit) {
  if (e.ke_se.value > ke_se_limit) return AuditVerdict::kinetic_energy;
  if (e.added_mass.value > added_mass_limit) return AuditVerdict::added_mass;
  return AuditVerdict::within;
}

const char* to_string(AuditVerdict v) {
  switch (v) {
    case AuditVerdict::within: return "";
    case AuditVerdict::kinetic_energy: return "kinetic/strain energy ratio";
    case AuditVerdict::added_mass: return "added-mass ratio";
  }
  return "?";
}

}  // namespace meniscus
