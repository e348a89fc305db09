// SPDX-License-Identifier: MIT
// A [material.NAME] table of the deck: thermal properties, elastic properties and the constitutive law.
// Units are SI (m, s, kg, Pa, J, W) with temperatures in °C.
#pragma once
#include <string>

#include "meniscus/core/source_ref.hpp"
#include "meniscus/core/table.hpp"

namespace meniscus {

enum class MaterialModel { elastic_plastic, steel };

/// Heat conduction with an enthalpy method. density is constant (mass is conserved in the Lagrangian frame).
struct ThermalProperties {
  double density = 0.0;      ///< kg/m³
  Table1D conductivity;      ///< W/(m K) vs °C
  Table1D enthalpy;          ///< J/kg vs °C, strictly increasing, latent heat included
  Table1D liquid_fraction;   ///< 0..1 vs °C (default: linear between solidus and liquidus)
  double solidus = 0.0;      ///< °C
  double liquidus = 0.0;     ///< °C
  double latent_heat = 0.0;  ///< J/kg, released between solidus and liquidus (used for eq. 19)
};

struct ElasticProperties {
  Table1D youngs_modulus;  ///< Pa vs °C
  Table1D poisson_ratio;   ///< − vs °C
  Table1D thermal_strain;  ///< linear thermal strain ε_th vs °C (0 at the reference temperature, eq. 27)
};

/// Plain-carbon steel: constitutive laws and generated property tables (docs/materials.md). The composition gives
/// the solidus and liquidus when neither the deck nor a grade does (Won & Thomas 2001,
/// material/steel_solidification.hpp).
struct SteelConfig {
  double carbon = 0.27;                  ///< wt% C
  double manganese = 1.52;               ///< wt% Mn
  double silicon = 0.34;                 ///< wt% Si
  double phosphorus = 0.015;             ///< wt% P
  double sulfur = 0.012;                 ///< wt% S
  double cooling_rate = 10.0;            ///< °C/s through the mushy zone, for the computed solidus
  double liquid_yield_stress = 0.01e6;   ///< Pa, the near-zero-strength J2 model above the solidus
  double ferrite_switch = 0.10;          ///< δ law when (δ+α) > this fraction of the solid
  Table1D ferrite_fraction;              ///< optional user curve: (δ+α) share of the solid vs °C
  double reference_temperature = -1e30;  ///< TLE reference; < -1e29 means "the solidus"
};

struct MaterialConfig {
  SourceRef where;
  std::string name;
  MaterialModel model = MaterialModel::elastic_plastic;
  ThermalProperties thermal;
  ElasticProperties elastic;
  Table1D yield_stress;  ///< elastic_plastic: Pa vs °C
  SteelConfig steel;     ///< steel only
};

}  // namespace meniscus
