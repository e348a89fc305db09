// SPDX-License-Identifier: MIT
// Decks built in code for solver tests: the same plain structs parse_deck produces, without a TOML file.
#pragma once
#include <string>

#include "meniscus/input/deck.hpp"
#include "meniscus/input/material_tables.hpp"

namespace meniscus::test {

struct SimpleMaterial {
  double youngs_modulus = 200e9, poisson_ratio = 0.3, density = 7800.0;
  double yield_stress = 1e30;  ///< effectively elastic
  double conductivity = 30.0, specific_heat = 600.0, latent_heat = 0.0;
  double solidus = 5000.0, liquidus = 5001.0;  ///< far away: no phase change
  double expansion = 0.0, reference_temperature = 0.0;
};

inline MaterialConfig make_material(const SimpleMaterial& s, const std::string& name = "steel") {
  MaterialConfig m;
  m.name = name;
  m.model = MaterialModel::elastic_plastic;
  m.thermal.density = s.density;
  m.thermal.conductivity = Table1D(s.conductivity);
  m.thermal.solidus = s.solidus;
  m.thermal.liquidus = s.liquidus;
  m.thermal.latent_heat = s.latent_heat;
  m.thermal.enthalpy = enthalpy_from_specific_heat(Table1D(s.specific_heat), s.latent_heat, s.solidus, s.liquidus,
                                                   -500.0, std::max(6000.0, s.liquidus + 1000.0));
  m.thermal.liquid_fraction = linear_liquid_fraction(s.solidus, s.liquidus);
  m.elastic.youngs_modulus = Table1D(s.youngs_modulus);
  m.elastic.poisson_ratio = Table1D(s.poisson_ratio);
  m.elastic.thermal_strain = thermal_strain_from_expansion(s.expansion, s.reference_temperature, s.solidus, -500.0);
  m.yield_stress = Table1D(s.yield_stress);
  return m;
}

inline Deck make_deck(const MaterialConfig& m, Integration integration = Integration::reduced,
                      PlaneMode plane = PlaneMode::plane_strain, const std::string& group = "body") {
  Deck d;
  d.file = "test-deck";
  d.materials.push_back(m);
  BlockConfig b;
  b.group = group;
  b.material = m.name;
  b.integration = integration;
  b.plane = plane;
  b.skip_liquid = false;
  d.blocks.push_back(b);
  d.time.end_time = 1.0;
  d.time.bulk_viscosity = 0.0;
  return d;
}

inline MechanicalBc fixed(const std::string& group, bool x, bool y, bool z = false) {
  MechanicalBc bc;
  bc.group = group;
  bc.kind = MechanicalBcKind::fixed;
  bc.components = {x, y, z};
  return bc;
}

}  // namespace meniscus::test
