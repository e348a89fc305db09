// SPDX-License-Identifier: MIT
// Weiner & Boley (1963) semi-analytical solution: thermal stress in an unconstrained elastic–perfectly-plastic
// plate solidifying from a chilled face (J. Mech. Phys. Solids 11:145–154), with the constants of Table I of
// Koric, Hibbeler & Thomas (2009). The full derivation is in docs/verification.md; in short:
//
//   temperature  two-phase Neumann solution, front s(t) = 2 λ √(κ t), κ = k/(ρ c_p), λ from the Stefan condition
//                  St_s e^{-λ²}/erf λ − St_l e^{-λ²}/erfc λ = λ √π,  St_s = c_p (T_m − T_s)/L, St_l = c_p (T_0 − T_m)/L
//                T = T_s + (T_m − T_s) φ(ξ),  φ(ξ) = erf(λ ξ)/erf λ,  ξ = x/s(t)                (solid, ξ ≤ 1)
//   stress       σ_y = σ_z = σ, σ_x = 0, in-plane strain ε(t) uniform in x; biaxial law
//                  ε − ε_birth = σ/E' + α (T − T_m) + ε_p,  E' = E/(1 − ν),  |σ| ≤ σ_Y(T) = σ_Y0 (1 − φ)
//                The solution is self-similar: ε(t) = ε_0 + b ln t and σ depends on ξ only, with three zones
//                  0 ≤ ξ ≤ ξ1  compressive yield  σ = −σ_Y
//                  ξ1 < ξ < ξ2 elastic            σ = σ_Y(ξ2) − 2 E' b ln(ξ/ξ2) − E' α (T(ξ) − T(ξ2))
//                  ξ2 ≤ ξ ≤ 1  tensile yield      σ = +σ_Y
//                b from zero net force ∫₀¹ σ dξ = 0, ξ2 from the end of tensile loading, ξ1 from reaching −σ_Y.
//
// The body is semi-infinite: the thermal disturbance at x = 30 mm at 21 s changes T there by 0.13 K in the
// liquid (superheat 0.6 K) and moves the front by well under 1 µm (quantified in the tests and the doc).
#pragma once
#include <vector>

namespace meniscus {

/// Table I of Koric, Hibbeler & Thomas (2009). The FE-only devices (liquid modulus 14 GPa, 0.1 K mushy range,
/// 0.03 MPa yield at the solidus) are not part of the analytical problem.
struct WeinerBoleyParams {
  double conductivity = 33.0;           ///< k, W/(m K), both phases
  double specific_heat = 661.0;         ///< c_p, J/(kg K), both phases
  double density = 7500.0;              ///< ρ, kg/m³
  double latent_heat = 272e3;           ///< L, J/kg
  double melting_temperature = 1494.4;  ///< T_m, °C
  double initial_temperature = 1495.0;  ///< T_0 ≥ T_m, °C (the superheat is T_0 − T_m)
  double surface_temperature = 1000.0;  ///< T_s < T_m, °C, imposed at x = 0 for t > 0
  double youngs_modulus = 40e9;         ///< E of the solid, Pa
  double poisson_ratio = 0.3;           ///< ν
  double expansion = 2e-5;              ///< α, 1/K
  double surface_yield_stress = 20e6;   ///< σ_Y at T_s, Pa; falls linearly to 0 at T_m
};

/// Zone boundaries and landmarks of the self-similar stress profile, in ξ = x/s(t) ∈ [0, 1].
struct WeinerBoleyZones {
  double compressive_end = 0.0;  ///< ξ1: compressive yield for ξ ≤ ξ1
  double zero_crossing = 0.0;    ///< ξ0 ∈ (ξ1, ξ2): σ = 0
  double peak_tension = 0.0;     ///< ξp: position of the maximum of σ (in the elastic zone)
  double tensile_start = 0.0;    ///< ξ2: tensile yield for ξ ≥ ξ2 up to the front
};

/// One sampled profile, SI units.
struct WeinerBoleyProfile {
  std::vector<double> x;            ///< m from the chill face
  std::vector<double> temperature;  ///< °C
  std::vector<double> stress;       ///< σ_y = σ_z, Pa
};

class WeinerBoley {
 public:
  /// Solves for λ, b and the zone boundaries. Throws InputError for non-physical parameters or for parameters
  /// outside the regime the three-zone derivation covers (docs/verification.md lists the conditions).
  explicit WeinerBoley(const WeinerBoleyParams& params = {});

  const WeinerBoleyParams& params() const { return p_; }
  double front_constant() const { return lambda_; }          ///< λ, s = 2 λ √(κ t)
  double thermal_diffusivity() const { return kappa_; }      ///< κ, m²/s
  double biaxial_modulus() const { return biaxial_modulus_; }  ///< E' = E/(1 − ν), Pa
  /// b in ε(t) = ε_0 + b ln t: the in-plane strain rate is b/t (1/s · s).
  double strain_log_coefficient() const { return strain_log_coefficient_; }
  const WeinerBoleyZones& zones() const { return zones_; }

  double front_position(double t) const;         ///< m; 0 for t ≤ 0
  double temperature(double x, double t) const;  ///< °C, x in m from the chill face; T_0 for t ≤ 0
  double stress(double x, double t) const;       ///< σ_y = σ_z in Pa (0 in the liquid and for t ≤ 0)
  double surface_stress(double t) const;         ///< σ(0, t), Pa (constant in time by self-similarity)
  double in_plane_strain_rate(double t) const;   ///< dε/dt = b/t, 1/s

  double yield_stress(double temperature) const;  ///< σ_Y(T), Pa: linear from σ_Y0 at T_s to 0 at T_m, 0 above
  double stress_at(double xi) const;              ///< σ(ξ), Pa, for ξ = x/s ≥ 0 (0 for ξ ≥ 1)
  double temperature_at(double xi) const;         ///< solid temperature T(ξ), °C, 0 ≤ ξ ≤ 1

  double peak_tension() const { return peak_tension_; }  ///< max σ, Pa
  double peak_tension_position(double t) const { return zones_.peak_tension * front_position(t); }  ///< m
  double zero_crossing_position(double t) const { return zones_.zero_crossing * front_position(t); }  ///< m
  double compressive_zone_end(double t) const { return zones_.compressive_end * front_position(t); }  ///< m
  double tensile_zone_start(double t) const { return zones_.tensile_start * front_position(t); }      ///< m

  /// `points` ≥ 2 equally spaced samples on [0, depth] (m) at time t (s).
  WeinerBoleyProfile sample_profile(double t, double depth, int points) const;

 private:
  WeinerBoleyParams p_;
  double kappa_ = 0.0;                   ///< m²/s
  double lambda_ = 0.0;                  ///< front constant
  double erf_lambda_ = 0.0;              ///< erf λ
  double biaxial_modulus_ = 0.0;         ///< E', Pa
  double thermal_stress_scale_ = 0.0;    ///< S = E' α (T_m − T_s), Pa
  double strain_log_coefficient_ = 0.0;  ///< b
  double elastic_offset_ = 0.0;          ///< C0 = σ_Y(ξ2) + S φ(ξ2), Pa: σ_E = C0 − 2E'b ln(ξ/ξ2) − S φ(ξ)
  double peak_tension_ = 0.0;            ///< Pa
  WeinerBoleyZones zones_;
};

}  // namespace meniscus
