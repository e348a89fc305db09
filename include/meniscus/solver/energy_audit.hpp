// SPDX-License-Identifier: MIT
// The energy and heat audit of a run (Koric, Hibbeler & Thomas 2009, §2.2): mass scaling is acceptable while
// the kinetic energy stays a small fraction of the strain energy (their 5 %), so inertia does not alter the
// quasi-static solution; the heat that entered through the boundary must equal the change of stored enthalpy.
// Energies are J, per metre of depth in 2D.
#pragma once

#include "meniscus/solver/step_sums.hpp"

namespace meniscus {

struct EnergyAudit {
  double kinetic = 0.0;           ///< ½ Σ m v² with the scaled masses, at n+½
  double strain = 0.0;            ///< elastic strain energy
  double hourglass = 0.0;         ///< hourglass energy
  double plastic_work = 0.0;      ///< accumulated inelastic dissipation
  double boundary_heat = 0.0;     ///< heat that entered through the boundary since t = 0
  double stored_enthalpy_change = 0.0;  ///< Σ C (H − H₀)
  /// max KE/(SE + plastic work), counted from 1 % of the run's end time after strain energy first appears, and
  /// only on steps whose SE + W_p is within 1 % of its largest value so far: the ratio means nothing while the
  /// first solidified cells hold next to no strain energy.
  double max_ke_se_ratio = 0.0;
  double max_stored = 0.0;        ///< largest SE + W_p seen
  double first_stored_time = -1.0;  ///< when SE + W_p first became positive, s
  double max_added_mass_ratio = 0.0;
  double added_mass_ratio = 0.0;  ///< current
};

/// What the audit found wrong with a step.
enum class EnergyAlarm { none, non_finite, runaway };

/// Adds step `steps` (ending at `time`) to the audit: the totals of the step, the kinetic energy of the
/// out-of-plane DOF, the initial stored enthalpy and the run's end time. Every 256 steps the kinetic energy is
/// compared with `ke_checkpoint` (then updated): an unstable mode grows by orders of magnitude within a few
/// hundred steps, long before it overflows.
EnergyAlarm record_step(EnergyAudit& audit, const StepTotals& totals, double out_of_plane_kinetic, double enthalpy0,
                        long steps, double time, double end_time, double& ke_checkpoint);

}  // namespace meniscus
