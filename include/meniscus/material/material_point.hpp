// SPDX-License-Identifier: MIT
// The material-point contract every constitutive model follows (the concept MaterialLaw below).
//
// A model is a struct with nested `Params` (read once per block) and `State` (trivially copyable history,
// double-buffered by the solver and copied as bytes into checkpoints) and static, pure functions:
//
//   static Params        make_params(const MaterialConfig&);
//   static PointResponse update(const Params&, const State& old, const PointInput&, State& next);
//   static void          make_stress_free(const Params&, const Voigt6& strain, double temperature, State& s);
//   static double        equivalent_plastic_strain(const State&);   // for output (≥ 0)
//   static int           active_law(const State&);                  // ActiveLaw, for output
//   static void          tangent(const Params&, const State& old, const PointInput&, const State& next,
//                                const PointResponse&, Tangent6& d);   // consistent dσ/dε (implicit only)
//
// Inputs are the TOTAL small strain at t_{n+1} (3-D, so 2-D elements pass ε_zz = 0 or the generalized plane
// strain value), the temperature at t_{n+1} and the step. The model subtracts its own thermal strain. It
// returns the Cauchy stress and the current tangent bulk and shear moduli the stable step needs. Nothing is
// allocated and nothing is hidden: the same call at a material point (tests, `meniscus material-point`) and in
// an element gives the same answer. `tangent` is a separate call fed by the update's inputs and result
// (material/tangent.hpp), so the explicit path, which needs only K and G, never computes it.
#pragma once
#include <array>
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "meniscus/core/voigt.hpp"
#include "meniscus/material/material_config.hpp"

namespace meniscus {

struct PointInput {
  Voigt6 strain{};           ///< total strain at t_{n+1} (tensor shear components)
  double temperature = 0.0;  ///< °C at t_{n+1}
  double dt = 0.0;           ///< s
};

struct PointResponse {
  Voigt6 stress{};             ///< Pa
  double bulk_modulus = 0.0;   ///< Pa, tangent (elastic) K for the wave speed
  double shear_modulus = 0.0;  ///< Pa, tangent (elastic) G for the wave speed
  double dissipation = 0.0;    ///< J/m³ of inelastic work in this step
  int iterations = 0;          ///< local Newton iterations (0 for elastic or closed-form updates)
  bool converged = true;       ///< false: the local solve failed; the solver stops and reports the point
};

/// Consistent tangent dσ/dγ, row-major 6×6, engineering shear strains (material/tangent.hpp).
using Tangent6 = std::array<double, 36>;

/// Which constitutive law acted at a point in its last update (HDF5 field `active_law`).
enum class ActiveLaw : std::int32_t { elastic = 0, liquid = 1, kozlowski = 2, delta_ferrite = 3, plastic = 4 };

/// The contract as a concept: the solver instantiates its element loops only for models that meet it.
template <class M>
concept MaterialLaw =
    std::is_trivially_copyable_v<typename M::State> &&
    requires(const typename M::Params& p, const typename M::State& old, typename M::State& next,
             const PointInput& in, const MaterialConfig& config, const Voigt6& strain, double temperature) {
      { M::make_params(config) } -> std::same_as<typename M::Params>;
      { M::update(p, old, in, next) } -> std::same_as<PointResponse>;
      { M::make_stress_free(p, strain, temperature, next) } -> std::same_as<void>;
      { M::equivalent_plastic_strain(old) } -> std::convertible_to<double>;
      { M::active_law(old) } -> std::convertible_to<int>;
    };

}  // namespace meniscus
