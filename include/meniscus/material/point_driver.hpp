// SPDX-License-Identifier: MIT
// Material-point drivers: one point under a prescribed strain and temperature history, no mesh.
//
// Uniaxial stress: ε_xx is prescribed, ε_yy = ε_zz are iterated until σ_yy = σ_zz = 0 (the point is isotropic
// and starts stress-free, so the two lateral strains stay equal). Equal-biaxial stress: ε_xx = ε_yy prescribed,
// ε_zz iterated until σ_zz = 0. The lateral iteration is a secant method started with the elastic slope
// (∂σ_yy/∂ε_lat = 2K + 2μ/3 uniaxial, K + 4μ/3 biaxial); each evaluation is a pure model update from the same
// old state, so the converged step is exactly the model's answer for that strain.
//
// The 1-D reference driver integrates the same steel laws on the scalar problem σ = E(ε − ε_th − ε_ie), i.e. the
// specification's §3.3 step 9 "replace 3μ by E"; the 3-D uniaxial driver must agree with it to round-off.
#pragma once
#include <string>
#include <vector>

#include "meniscus/core/table.hpp"
#include "meniscus/material/material_config.hpp"
#include "meniscus/material/material_point.hpp"
#include "meniscus/material/steel.hpp"

namespace meniscus {

enum class StressState { uniaxial, equal_biaxial };

/// "elastic", "liquid", "kozlowski", "delta_ferrite", "plastic".
const char* active_law_name(ActiveLaw law);

/// The prescribed history. The axial strain goes from 0 through each target in turn at |rate|, in steps of dt
/// (the last step of each leg is shortened to land on the target); the temperature follows the table in time.
struct PointHistory {
  StressState mode = StressState::uniaxial;
  std::vector<double> target_strains{0.01};  ///< axial strain targets, −
  double strain_rate = 1e-4;                 ///< 1/s, magnitude
  double dt = 0.1;                           ///< s
  Table1D temperature{1300.0};               ///< °C vs s
};

/// One output row (the CSV of `meniscus material-point`).
struct PointRecord {
  double time = 0.0;                ///< s
  double strain = 0.0;              ///< prescribed axial total strain, −
  double stress = 0.0;              ///< axial stress σ_xx, Pa
  double inelastic_strain = 0.0;    ///< axial inelastic strain relative to the stress-free start, −
  double equivalent_strain = 0.0;   ///< the model's equivalent inelastic strain (signed for steel), −
  double temperature = 0.0;         ///< °C
  ActiveLaw law = ActiveLaw::elastic;
  int iterations = 0;               ///< local Newton iterations of the last model call
};

struct PointRun {
  std::vector<PointRecord> records;  ///< starts with the stress-free state at t = 0
  bool converged = true;
  std::string failure;               ///< when not converged: the point, its state and inputs
};

/// Runs a history with model M (Steel or ElasticPlastic).
template <class M>
PointRun run_point_history(const typename M::Params& p, const PointHistory& h);

/// Picks the model from m.model (params built once) and runs the history.
PointRun run_material_point(const MaterialConfig& m, const PointHistory& h);

/// The 1-D reference (uniaxial stress only).
struct Steel1DState {
  double inelastic_strain = 0.0;   ///< −
  double equivalent_strain = 0.0;  ///< signed, −
  ActiveLaw law = ActiveLaw::elastic;
};
struct Steel1DResponse {
  double stress = 0.0;  ///< Pa
  int iterations = 0;
  bool converged = true;
};
Steel1DResponse update_steel_1d(const Steel::Params& p, const Steel1DState& old, double strain, double temperature,
                                double dt, Steel1DState& next);
PointRun run_steel_1d_history(const Steel::Params& p, const PointHistory& h);

}  // namespace meniscus
