// SPDX-License-Identifier: MIT
// The energy and heat audit of a run (Koric, Hibbeler & Thomas 2009, §2.2): mass scaling is acceptable while
// the kinetic energy stays a small fraction of the strain energy (their 5 %), so inertia does not alter the
// quasi-static solution; the heat that entered through the boundary must equal the change of stored enthalpy.
// Energies are J, per metre of depth in 2D.
//
// The kinetic/stored energy ratio is taken over windows of `window` steps (the mass-scaling interval), from the
// first step:
//   R_w = KE_w / mean_w(SE + W_p),   KE_w = ½ Σ_i m_i |u_i(t₁) − u_i(t₀)|² / (t₁ − t₀)²
// KE_w is the kinetic energy of the window's mean motion. A cell is born stiff when the front passes it and rings
// for a few steps whatever the step: the period of that ringing is a fixed number of steps, its energy is the
// strain energy of the step load, so a smaller step does not lower it (the instantaneous KE/SE of the first
// Weiner–Boley steps is 15, then 0.5, on a run that meets every accuracy criterion). It moves the nodes to and
// fro, not along, and the mean velocity over a window of many ringing periods leaves it out. What the window
// keeps is the slow motion the load drives — the contraction of the shell, the squeeze of the taper — whose
// kinetic energy with the scaled masses grows as Δt²: the inertia the paper's criterion is about, and one that
// a smaller step lowers. The criterion is about the shell: a window counts once some cell is solid (every node
// at or below its solidus). Before, the slice is liquid or mushy, has no strength to speak of (a fluid's
// kinetic/strain energy ratio says nothing about quasi-static stresses; the billet's squeezed liquid slice
// reaches 0.29) and no shell whose stresses inertia could alter (such a window still steers the automatic step,
// as steering_ratio). A window without stored energy has no ratio
// either. Nothing depends on the run's end time. The audit keeps the peak of R_w and of the added-mass ratio with the time and
// step where each happened.
#pragma once

#include <cstdint>
#include <span>

#include "meniscus/core/exact_sum.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/solver/step_sums.hpp"

namespace meniscus {

/// The largest value of an audited quantity and where it happened.
struct AuditPeak {
  double value = 0.0;
  double time = 0.0;  ///< s, at the end of the window (or step) that set it
  long step = 0;
  void offer(double v, double t, long s) {
    if (v > value) value = v, time = t, step = s;
  }
};

struct EnergyAudit {
  double kinetic = 0.0;           ///< ½ Σ m v² with the scaled masses, at n+½
  double strain = 0.0;            ///< elastic strain energy
  double hourglass = 0.0;         ///< hourglass energy
  double plastic_work = 0.0;      ///< accumulated inelastic dissipation
  double boundary_heat = 0.0;     ///< heat that entered through the boundary since t = 0
  double stored_enthalpy_change = 0.0;  ///< Σ C (H − H₀)
  double window_stored = 0.0;     ///< Σ (SE + W_p) over the steps of the open window
  int window_steps = 0;           ///< steps in the open window
  bool window_full = false;       ///< the last recorded step filled the window: close_window is due
  double ke_se_ratio = 0.0;       ///< R_w of the last closed window (0 before the first or without stored energy)
  double steering_ratio = 0.0;    ///< the same ratio counted without a shell too: what the automatic step steers on
  bool shell = false;             ///< the last closed window had a solid cell
  AuditPeak ke_se;                ///< peak R_w
  AuditPeak added_mass;           ///< peak added-mass ratio
  double added_mass_ratio = 0.0;  ///< current
};

/// What the audit found wrong with a step.
enum class EnergyAlarm { none, non_finite, runaway };

/// Adds step `steps` (ending at `time`) to the audit: the totals of the step, the kinetic energy of the
/// out-of-plane DOF, the initial stored enthalpy; the window is full after `window` steps. Every 256 steps the
/// kinetic energy is compared with `ke_checkpoint` (then updated): an unstable mode grows by orders of magnitude
/// within a few hundred steps, long before it overflows.
EnergyAlarm record_step(EnergyAudit& audit, const StepTotals& totals, double out_of_plane_kinetic, double enthalpy0,
                        long steps, double time, int window, double& ke_checkpoint);

/// ½ Σ m_i |(u_i − u0_i)/duration − v_ref,i|² over `nodes` (this rank's part of KE_w). `reference` is the
/// motion the molds carry the strand with (time.reference_motion = "mold"), empty when it rests: that motion is
/// the quasi-static one, and only the departure from it is inertia that mass scaling inflates.
/// Summed exactly (core/exact_sum.hpp): the automatic step depends on it, and must not on the rank count.
ExactSum mean_motion_kinetic(std::span<const double> mass, std::span<const double> u, std::span<const double> u0,
                             std::span<const std::int32_t> nodes, double duration,
                             std::span<const double> reference = {});
/// Whether some local cell has every node at or below its block's solidus.
bool any_solid_cell(const Model& model);
/// Closes the full window with KE_w (summed over every rank, the out-of-plane DOF included): R_w, and its peak
/// when `shell` (some cell is solid on some rank).
void close_window(EnergyAudit& audit, double mean_kinetic, bool shell, double time, long steps);

/// Which limit a finished run's audit is outside, if any.
enum class AuditVerdict { within, kinetic_energy, added_mass };

/// The first criterion whose peak exceeds its limit (KE/SE before added mass).
AuditVerdict judge(const EnergyAudit& audit, double ke_se_limit, double added_mass_limit);
/// "kinetic/strain energy ratio", "added-mass ratio" ("" within the limits).
const char* to_string(AuditVerdict verdict);

}  // namespace meniscus
