// SPDX-License-Identifier: MIT
// Material-point drivers (see the header).
#include "meniscus/material/point_driver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "meniscus/core/error.hpp"
#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/elastic_trial.hpp"
#include "meniscus/material/kozlowski.hpp"
#include "meniscus/material/zhu_delta_ferrite.hpp"

namespace meniscus {
namespace {

constexpr int lateral_iteration_cap = 100;
constexpr double max_steps = 2e8;

// ---- per-model accessors used by the generic driver
double axial_inelastic(const Steel::State& s) { return s.inelastic_strain[0]; }
double axial_inelastic(const ElasticPlastic::State& s) { return s.plastic_strain[0]; }
double signed_equivalent(const Steel::State& s) { return s.equivalent_strain; }
double signed_equivalent(const ElasticPlastic::State& s) { return s.equivalent_plastic_strain; }
const Voigt6& inelastic_tensor(const Steel::State& s) { return s.inelastic_strain; }
const Voigt6& inelastic_tensor(const ElasticPlastic::State& s) { return s.plastic_strain; }

std::string describe(const Voigt6& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}]", v[0], v[1], v[2], v[3], v[4], v[5]);
}

/// Walks the prescribed history: calls step(axial_strain, temperature, dt, time) until it returns false.
template <class Step>
void walk_history(const PointHistory& h, Step&& step) {
  if (!(h.strain_rate > 0.0) || !std::isfinite(h.strain_rate))
    throw InputError(fmt::format("material point: strain rate must be > 0, got {}", h.strain_rate));
  if (!(h.dt > 0.0) || !std::isfinite(h.dt))
    throw InputError(fmt::format("material point: step size must be > 0, got {}", h.dt));
  if (h.temperature.empty()) throw InputError("material point: no temperature given");
  double time = 0.0;
  double strain = 0.0;
  for (double target : h.target_strains) {
    const double leg_time = std::abs(target - strain) / h.strain_rate;
    const double steps = std::ceil(leg_time / h.dt * (1.0 - 1e-12));
    if (steps > max_steps)
      throw InputError(fmt::format("material point: {:.3g} steps to reach strain {}; raise the step size", steps, target));
    const double start = strain;
    const double direction = target >= start ? 1.0 : -1.0;
    double leg_clock = 0.0;
    for (long k = 1; k <= static_cast<long>(steps); ++k) {
      const double t_k = k == static_cast<long>(steps) ? leg_time : std::min(static_cast<double>(k) * h.dt, leg_time);
      const double dt = t_k - leg_clock;
      leg_clock = t_k;
      time += dt;
      const double e = k == static_cast<long>(steps) ? target : start + direction * h.strain_rate * t_k;
      if (!step(e, h.temperature(time), dt, time)) return;
    }
    strain = target;
  }
}

/// One driven step: iterates the free strain until the free stress vanishes. Returns false on failure.
template <class M>
bool drive_step(const typename M::Params& p, const typename M::State& old, StressState mode, double axial,
                double& lateral, double temperature, double dt, typename M::State& next, PointResponse& r,
                int& lateral_iterations) {
  const bool uni = mode == StressState::uniaxial;
  auto evaluate = [&](double lat) {
    const PointInput in{uni ? Voigt6{axial, lat, lat, 0, 0, 0} : Voigt6{axial, axial, lat, 0, 0, 0}, temperature, dt};
    r = M::update(p, old, in, next);
    return uni ? r.stress[1] : r.stress[2];
  };
  double residual = evaluate(lateral);
  const double lambda = r.bulk_modulus - 2.0 / 3.0 * r.shear_modulus;
  double slope = uni ? 2.0 * (lambda + r.shear_modulus) : lambda + 2.0 * r.shear_modulus;
  // Round-off floor: the elastic strain ε − ε_th − ε_ie is a difference of strains as large as the stored
  // inelastic strain (which carries the thermal offset of the stress-free state, ~1e-2), so strains below a few
  // ulps of that and the stresses they make are noise.
  double strain_scale = std::max(std::abs(axial), std::abs(lateral));
  for (double e : inelastic_tensor(old)) strain_scale = std::max(strain_scale, std::abs(e));
  const double strain_noise = 4.0 * std::numeric_limits<double>::epsilon() * strain_scale;
  const double stress_noise = 2.0 * slope * strain_noise;
  for (lateral_iterations = 1; lateral_iterations <= lateral_iteration_cap; ++lateral_iterations) {
    if (!r.converged || !std::isfinite(residual)) return false;
    if (std::abs(residual) <= std::max(1e-13 * std::abs(r.stress[0]), stress_noise)) return true;
    const double trial = lateral - residual / slope;
    if (std::abs(trial - lateral) <= strain_noise) return true;
    const double new_residual = evaluate(trial);
    const double secant = (new_residual - residual) / (trial - lateral);
    if (std::isfinite(secant) && secant > 0.0) slope = secant;
    lateral = trial;
    residual = new_residual;
  }
  return false;
}

}  // namespace

const char* active_law_name(ActiveLaw law) {
  switch (law) {
    case ActiveLaw::elastic: return "elastic";
    case ActiveLaw::liquid: return "liquid";
    case ActiveLaw::kozlowski: return "kozlowski";
    case ActiveLaw::delta_ferrite: return "delta_ferrite";
    case ActiveLaw::plastic: return "plastic";
  }
  return "unknown";
}

template <class M>
PointRun run_point_history(const typename M::Params& p, const PointHistory& h) {
  PointRun run;
  typename M::State state{};
  const double t0 = h.temperature.empty() ? 0.0 : h.temperature(0.0);
  M::make_stress_free(p, voigt_zero, t0, state);
  const double inelastic0 = axial_inelastic(state);
  run.records.push_back({0.0, 0.0, 0.0, 0.0, signed_equivalent(state), t0, state.law, 0});
  const bool uni = h.mode == StressState::uniaxial;
  double lateral = 0.0;
  double lateral_ratio = uni ? -0.3 : -0.3 / 0.35;  // elastic −ν and −2ν/(1−ν) for the first guess
  double last_axial = 0.0;
  long step_count = 0;
  walk_history(h, [&](double axial, double temperature, double dt, double time) {
    ++step_count;
    typename M::State next{};
    PointResponse r;
    int lateral_iterations = 0;
    const double lateral_old = lateral;
    lateral += lateral_ratio * (axial - last_axial);
    if (!drive_step<M>(p, state, h.mode, axial, lateral, temperature, dt, next, r, lateral_iterations)) {
      run.converged = false;
      run.failure = fmt::format(
          "material point failed at step {} (t = {:.17g} s): law {}, local Newton {} ({} iterations), lateral "
          "iteration {} ({} iterations); inputs: T = {:.17g} °C, dt = {:.17g} s, axial strain = {:.17g}, lateral "
          "strain = {:.17g}; old state: inelastic strain {}, equivalent strain {:.17g}; last stress {} Pa",
          step_count, time, active_law_name(next.law), r.converged ? "converged" : "NOT converged", r.iterations,
          r.converged ? "NOT converged" : "not reached", lateral_iterations, temperature, dt, axial, lateral,
          describe(inelastic_tensor(state)), signed_equivalent(state), describe(r.stress));
      return false;
    }
    if (axial != last_axial) lateral_ratio = (lateral - lateral_old) / (axial - last_axial);
    last_axial = axial;
    state = next;
    run.records.push_back({time, axial, r.stress[0], axial_inelastic(state) - inelastic0, signed_equivalent(state),
                           temperature, state.law, r.iterations});
    return true;
  });
  return run;
}

template PointRun run_point_history<Steel>(const Steel::Params&, const PointHistory&);
template PointRun run_point_history<ElasticPlastic>(const ElasticPlastic::Params&, const PointHistory&);

PointRun run_material_point(const MaterialConfig& m, const PointHistory& h) {
  switch (m.model) {
    case MaterialModel::steel: return run_point_history<Steel>(Steel::make_params(m), h);
    case MaterialModel::elastic_plastic: return run_point_history<ElasticPlastic>(ElasticPlastic::make_params(m), h);
  }
  throw InputError("material '" + m.name + "': unknown model");
}

Steel1DResponse update_steel_1d(const Steel::Params& p, const Steel1DState& old, double strain, double temperature,
                                double dt, Steel1DState& next) {
  next = old;
  Steel1DResponse r;
  const double e = p.youngs_modulus(temperature);
  const double eth = p.thermal_strain(std::min(temperature, p.solidus));
  const double trial = e * (strain - eth - old.inelastic_strain);
  const ActiveLaw law = Steel::select_law(p, temperature);
  next.law = law;
  if (law == ActiveLaw::liquid) {
    next.equivalent_strain = 0.0;
    const double excess = std::abs(trial) - p.liquid_yield_stress;
    if (excess <= 0.0) {
      r.stress = trial;
      return r;
    }
    next.inelastic_strain += std::copysign(excess / e, trial);
    r.stress = std::copysign(p.liquid_yield_stress, trial);
    return r;
  }
  if (law == ActiveLaw::elastic || trial == 0.0 || !(dt > 0.0)) {
    r.stress = trial;
    return r;
  }
  const CreepIncrement inc =
      law == ActiveLaw::kozlowski
          ? kozlowski_increment(kozlowski_coefficients_log_fc(temperature, p.kozlowski_log_fc), 1e-6 * trial,
                                old.equivalent_strain, 1e-6 * e, dt)
          : zhu_increment(zhu_coefficients(temperature, p.zhu_fdc), 1e-6 * trial, old.equivalent_strain, 1e-6 * e, dt);
  r.iterations = inc.iterations;
  r.converged = inc.converged;
  next.inelastic_strain += inc.increment;
  next.equivalent_strain += inc.increment;
  r.stress = trial - e * inc.increment;
  return r;
}

PointRun run_steel_1d_history(const Steel::Params& p, const PointHistory& h) {
  if (h.mode != StressState::uniaxial) throw InputError("the 1-D reference driver is uniaxial only");
  PointRun run;
  const double t0 = h.temperature.empty() ? 0.0 : h.temperature(0.0);
  Steel1DState state;
  state.inelastic_strain = -p.thermal_strain(std::min(t0, p.solidus));  // stress-free start
  state.law = Steel::select_law(p, t0);  // as Steel::make_stress_free: the law that holds at the start
  const double inelastic0 = state.inelastic_strain;
  run.records.push_back({0.0, 0.0, 0.0, 0.0, 0.0, t0, state.law, 0});
  walk_history(h, [&](double strain, double temperature, double dt, double time) {
    Steel1DState next;
    const Steel1DResponse r = update_steel_1d(p, state, strain, temperature, dt, next);
    if (!r.converged) {
      run.converged = false;
      run.failure = fmt::format("1-D point failed at t = {:.17g} s: T = {:.17g} °C, dt = {:.17g} s, strain = {:.17g}, "
                                "old inelastic strain {:.17g}, equivalent strain {:.17g}",
                                time, temperature, dt, strain, state.inelastic_strain, state.equivalent_strain);
      return false;
    }
    state = next;
    run.records.push_back({time, strain, r.stress, state.inelastic_strain - inelastic0, state.equivalent_strain,
                           temperature, state.law, r.iterations});
    return true;
  });
  return run;
}

}  // namespace meniscus
