// SPDX-License-Identifier: MIT
#include "meniscus/solver/energy_audit.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

EnergyAlarm record_step(EnergyAudit& e, const StepTotals& t, double out_of_plane_kinetic, double enthalpy0,
                        long steps, double time, double end_time, double& ke_checkpoint) {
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
  const double stored = e.strain + e.plastic_work;
  e.max_stored = std::max(e.max_stored, stored);
  if (stored > 0.0 && e.first_stored_time < 0.0) e.first_stored_time = time;
  if (stored > 0.0 && stored >= 0.01 * e.max_stored && time >= e.first_stored_time + 0.01 * end_time)
    e.max_ke_se_ratio = std::max(e.max_ke_se_ratio, ke / stored);
  e.max_added_mass_ratio = std::max(e.max_added_mass_ratio, e.added_mass_ratio);
  return EnergyAlarm::none;
}

}  // namespace meniscus
