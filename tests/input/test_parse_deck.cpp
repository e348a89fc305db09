// SPDX-License-Identifier: MIT
// Good decks: every value lands in the right struct field, defaults equal the struct defaults, overrides win,
// the generated enthalpy holds exactly the latent and sensible heat, and the resolved echo parses back to the
// same deck. Mesh validation against a hand-built mesh with the Weiner–Boley groups.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/input/deck_schema.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

namespace {

fs::path good(const std::string& name) { return fs::path(MENISCUS_SOURCE_DIR) / "tests/input/good" / name; }

/// The groups of meshes/weiner_boley_2d.geo, with a token cell and facet each (validation only reads names).
Mesh weiner_boley_mesh(CellKind kind = CellKind::quad4) {
  Mesh m;
  m.kind = kind;
  m.coordinates.assign(3 * nodes_per_cell(kind), 0.0);
  CellBlock slab;
  slab.name = "slab";
  for (int i = 0; i < nodes_per_cell(kind); ++i) slab.cells_to_nodes.push_back(i);
  m.blocks.push_back(slab);
  for (const char* name : {"chill", "liquid_side", "bottom", "top"}) {
    FacetSet f;
    f.name = name;
    for (int i = 0; i < nodes_per_facet(kind); ++i) f.facets_to_nodes.push_back(i);
    f.facets_to_cells.push_back(0);
    m.facet_sets.push_back(f);
    m.node_sets.push_back(NodeSet{name, {0, 1}});
  }
  m.node_sets.push_back(NodeSet{"corner", {0}});  // a point group: a node set without facets
  return m;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST(ParseDeck, FullDeckLandsInTheRightFields) {
  const Deck d = parse_deck(good("weiner_boley.toml"));
  EXPECT_EQ(d.mesh.file, (fs::path(MENISCUS_SOURCE_DIR) / "meshes/weiner_boley_2d.geo").lexically_normal());
  ASSERT_EQ(d.mesh.parameters.size(), 2u);
  EXPECT_EQ(d.mesh.parameters[0].first, "L");  // TOML tables are ordered by key
  EXPECT_DOUBLE_EQ(d.mesh.parameters[1].second, 1.0e-4);
  EXPECT_EQ(d.mesh.where.line, 3);

  ASSERT_EQ(d.materials.size(), 1u);
  const MaterialConfig& m = d.materials[0];
  EXPECT_EQ(m.name, "table1");
  EXPECT_EQ(m.model, MaterialModel::elastic_plastic);
  EXPECT_DOUBLE_EQ(m.thermal.density, 7500.0);
  EXPECT_DOUBLE_EQ(m.thermal.conductivity(1250.0), 31.5);  // linear between (1000, 30) and (1500, 33)
  EXPECT_DOUBLE_EQ(m.thermal.latent_heat, 272.0e3);
  EXPECT_NEAR(m.elastic.youngs_modulus(1494.4), 27.0e9, 1.0);  // 1494.4 is the midpoint up to rounding of T
  EXPECT_DOUBLE_EQ(m.elastic.poisson_ratio(800.0), 0.3);
  EXPECT_DOUBLE_EQ(m.yield_stress(1000.0), 20.0e6);
  // Thermal strain α (min(T, T_s) − T_ref): linear below the solidus, frozen above.
  EXPECT_NEAR(m.elastic.thermal_strain(1000.0), 2.0e-5 * (1000.0 - 1494.4), 1e-15);
  EXPECT_NEAR(m.elastic.thermal_strain(1600.0), 2.0e-5 * (1494.35 - 1494.4), 1e-15);
  // Liquid fraction linear across the mushy interval.
  EXPECT_DOUBLE_EQ(m.thermal.liquid_fraction(1494.35), 0.0);
  EXPECT_NEAR(m.thermal.liquid_fraction(1494.4), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.thermal.liquid_fraction(1494.45), 1.0);

  ASSERT_EQ(d.blocks.size(), 1u);
  EXPECT_EQ(d.blocks[0].integration, Integration::full);
  EXPECT_EQ(d.blocks[0].plane, PlaneMode::plane_strain);
  EXPECT_TRUE(d.blocks[0].plane_given);
  EXPECT_DOUBLE_EQ(d.blocks[0].hourglass_stiffness, 0.1);
  EXPECT_FALSE(d.blocks[0].skip_liquid);
  EXPECT_EQ(d.blocks[0].where.key, "block[0].group");

  ASSERT_EQ(d.thermal_bcs.size(), 3u);
  EXPECT_EQ(d.thermal_bcs[0].kind, ThermalBcKind::temperature);
  EXPECT_DOUBLE_EQ(d.thermal_bcs[0].value(0.5), 0.5 * (1495.0 + 1000.0));
  EXPECT_EQ(d.thermal_bcs[1].kind, ThermalBcKind::convection);
  EXPECT_DOUBLE_EQ(d.thermal_bcs[1].h(1500.0), 1500.0);
  EXPECT_DOUBLE_EQ(d.thermal_bcs[1].ambient, 150.0);
  EXPECT_EQ(d.thermal_bcs[2].kind, ThermalBcKind::flux);
  EXPECT_DOUBLE_EQ(d.thermal_bcs[2].value(3.0), -1.0e5);

  ASSERT_EQ(d.mechanical_bcs.size(), 4u);
  EXPECT_EQ(d.mechanical_bcs[0].kind, MechanicalBcKind::fixed);
  EXPECT_EQ(d.mechanical_bcs[0].components, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(d.mechanical_bcs[1].kind, MechanicalBcKind::tie);
  EXPECT_EQ(d.mechanical_bcs[2].kind, MechanicalBcKind::pressure);
  EXPECT_DOUBLE_EQ(d.mechanical_bcs[2].value(10.5), 0.5e5);
  EXPECT_EQ(d.mechanical_bcs[3].components, (std::array<bool, 3>{true, true, false}));

  EXPECT_DOUBLE_EQ(d.time.end_time, 21.0);
  EXPECT_DOUBLE_EQ(d.time.target_dt(0.0), 1.0e-4);
  EXPECT_EQ(d.time.mass_scaling_interval, 50);
  EXPECT_DOUBLE_EQ(d.time.safety_factor, 0.8);
  EXPECT_FALSE(d.time.thermal_subcycling);
  EXPECT_DOUBLE_EQ(d.time.bulk_viscosity, 0.1);
  EXPECT_DOUBLE_EQ(d.time.energy_ratio_warning, 0.02);
  EXPECT_DOUBLE_EQ(d.time.checkpoint_every, 5.0);
  EXPECT_DOUBLE_EQ(d.time.progress_interval, 2.0);

  EXPECT_DOUBLE_EQ(d.output.interval, 1.0);
  EXPECT_EQ(d.output.times, (std::vector<double>{5.0, 21.0}));
  EXPECT_EQ(d.output.fields, (std::vector<std::string>{"temperature", "stress", "liquid_fraction"}));
  ASSERT_EQ(d.output.probes.size(), 1u);
  EXPECT_EQ(d.output.probes[0].points, 301);
  EXPECT_EQ(d.output.probes[0].end, (std::array<double, 3>{0.03, 0.5e-4, 0.0}));  // [x, y] gets z = 0
}

TEST(ParseDeck, EnthalpyHoldsLatentPlusSensibleHeatExactly) {
  // cp piecewise linear: (1000, 600) (1400, 661) (1500, 700). Over [T_s, T_l] inside the last segment,
  // ∫cp = ΔT (cp(T_s) + cp(T_l)) / 2 exactly, and H jumps by the latent heat on top.
  const Deck d = parse_deck(good("weiner_boley.toml"));
  const Table1D& H = d.materials[0].thermal.enthalpy;
  const auto cp = [](double T) { return 661.0 + (700.0 - 661.0) * (T - 1400.0) / 100.0; };
  const double Ts = 1494.35, Tl = 1494.45;
  EXPECT_NEAR(H(Tl) - H(Ts), 272.0e3 + 0.5 * (cp(Ts) + cp(Tl)) * (Tl - Ts), 1e-9);
  // Sensible heat between two cp break points: trapezoid of a linear cp, exact.
  EXPECT_NEAR(H(1400.0) - H(1000.0), 0.5 * (600.0 + 661.0) * 400.0, 1e-9);
  EXPECT_TRUE(H.is_increasing());
  EXPECT_DOUBLE_EQ(H(0.0), 0.0);
  // The table covers the deck's temperatures with room to spare (it is held constant outside).
  EXPECT_LE(H.x().front(), -100.0);
  EXPECT_GE(H.x().back(), 2000.0);

  // Constant cp (the paper's 661 J/(kg K)): H(T_l) − H(T_s) = L + cp ΔT.
  const Deck m = parse_deck(good("minimal.toml"));
  const Table1D& Hm = m.materials[0].thermal.enthalpy;
  EXPECT_NEAR(Hm(Tl) - Hm(Ts), 272.0e3 + 661.0 * (Tl - Ts), 1e-9);
  EXPECT_NEAR(Hm(1200.0) - Hm(1000.0), 661.0 * 200.0, 1e-9);
}

TEST(ParseDeck, OmittedKeysTakeTheStructDefaults) {
  const Deck d = parse_deck(good("minimal.toml"));
  const BlockConfig b0{};
  EXPECT_EQ(d.blocks[0].integration, b0.integration);
  EXPECT_EQ(d.blocks[0].plane, b0.plane);
  EXPECT_FALSE(d.blocks[0].plane_given);
  EXPECT_EQ(d.blocks[0].hourglass_stiffness, b0.hourglass_stiffness);
  EXPECT_EQ(d.blocks[0].skip_liquid, b0.skip_liquid);
  const TimeControl t0{};
  EXPECT_EQ(d.time.target_dt.y(), t0.target_dt.y());
  EXPECT_EQ(d.time.fixed_dt, t0.fixed_dt);
  EXPECT_EQ(d.time.mass_scaling_interval, t0.mass_scaling_interval);
  EXPECT_EQ(d.time.safety_factor, t0.safety_factor);
  EXPECT_EQ(d.time.thermal_subcycling, t0.thermal_subcycling);
  EXPECT_EQ(d.time.bulk_viscosity, t0.bulk_viscosity);
  EXPECT_EQ(d.time.energy_ratio_warning, t0.energy_ratio_warning);
  EXPECT_EQ(d.time.checkpoint_every, t0.checkpoint_every);
  EXPECT_EQ(d.time.progress_interval, t0.progress_interval);
  EXPECT_EQ(d.time.auto_step, t0.auto_step);
  EXPECT_EQ(d.time.audit_window, t0.audit_window);
  EXPECT_EQ(d.time.added_mass_limit, t0.added_mass_limit);
  EXPECT_EQ(d.time.audit_fails_run, t0.audit_fails_run);
  const auto time_default = [](const char* key) { return std::stod(std::string(find_key(key)->default_toml)); };
  EXPECT_EQ(time_default("time.audit_window"), t0.audit_window);
  EXPECT_EQ(time_default("time.added_mass_limit"), t0.added_mass_limit);
  const OutputConfig o0{};
  EXPECT_EQ(d.output.interval, o0.interval);
  EXPECT_EQ(d.output.times, o0.times);
  EXPECT_EQ(d.output.fields, o0.fields);
  EXPECT_EQ(d.mesh.scale, MeshConfig{}.scale);
  EXPECT_TRUE(d.mesh.parameters.empty());
  // Steel keys are only read for model = "steel"; their schema defaults must still equal SteelConfig's.
  const SteelConfig s0{};
  const auto schema_default = [](const char* key) { return std::stod(std::string(find_key(key)->default_toml)); };
  EXPECT_EQ(schema_default("material.*.carbon"), s0.carbon);
  EXPECT_EQ(schema_default("material.*.liquid_yield_stress"), s0.liquid_yield_stress);
  EXPECT_EQ(schema_default("material.*.ferrite_switch"), s0.ferrite_switch);
  EXPECT_EQ(d.initial.temperature, 1495.0);
  EXPECT_EQ(schema_default("initial.temperature"), InitialConditions{}.temperature);
}

TEST(ParseDeck, TargetStepAutoAndTheAuditSwitch) {
  const Deck d = parse_deck(good("minimal.toml"), {"time.target_dt=auto", "time.audit=warn", "time.audit_window=200"});
  EXPECT_TRUE(d.time.auto_step);
  EXPECT_TRUE(d.time.mass_scaling());
  EXPECT_FALSE(d.time.audit_fails_run);
  EXPECT_EQ(d.time.audit_window, 200);
  const std::string msg = message_of([] { parse_deck(good("minimal.toml"), {"time.audit=maybe"}); });
  EXPECT_NE(msg.find("time.audit"), std::string::npos) << msg;
}

TEST(ParseDeck, OverridesReplaceDeckValuesBeforeValidation) {
  const Deck d = parse_deck(good("minimal.toml"),
                            {"time.end=5", "material.plate.density=7000", "block[0].integration=full",
                             "mesh.parameters.h=2e-4", "output.times=[1.0, 2.5]",
                             "material.plate.conductivity={ T = [0, 1000], value = [20, 40] }"});
  EXPECT_DOUBLE_EQ(d.time.end_time, 5.0);
  EXPECT_DOUBLE_EQ(d.materials[0].thermal.density, 7000.0);
  EXPECT_EQ(d.blocks[0].integration, Integration::full);
  ASSERT_EQ(d.mesh.parameters.size(), 1u);
  EXPECT_EQ(d.mesh.parameters[0].first, "h");
  EXPECT_DOUBLE_EQ(d.mesh.parameters[0].second, 2e-4);
  EXPECT_EQ(d.output.times, (std::vector<double>{1.0, 2.5}));
  EXPECT_DOUBLE_EQ(d.materials[0].thermal.conductivity(500.0), 30.0);

  // An overridden value is checked like a deck value, and the message names the --set argument.
  const std::string msg = message_of([] { parse_deck(good("minimal.toml"), {"thermal_bc[0].value=\"hot\""}); });
  EXPECT_NE(msg.find("minimal.toml: --set thermal_bc[0].value=\"hot\": thermal_bc[0].value: expected a number"),
            std::string::npos)
      << msg;
}

TEST(ParseDeck, ResolvedEchoParsesBackToTheSameDeck) {
  const Deck d = parse_deck(good("weiner_boley.toml"));
  const std::string echo = describe_deck(d);
  EXPECT_NE(echo.find("density = 7500"), std::string::npos);
  EXPECT_NE(echo.find("# kg/m³"), std::string::npos);
  EXPECT_NE(echo.find("mass_scaling_interval = 50"), std::string::npos);

  const fs::path again = fs::path(MENISCUS_BINARY_DIR) / "resolved_weiner_boley.toml";
  std::ofstream(again) << echo;
  const Deck e = parse_deck(again);
  const MaterialConfig &a = d.materials[0], &b = e.materials[0];
  EXPECT_EQ(a.thermal.enthalpy.x(), b.thermal.enthalpy.x());
  EXPECT_EQ(a.thermal.enthalpy.y(), b.thermal.enthalpy.y());
  EXPECT_EQ(a.thermal.conductivity.y(), b.thermal.conductivity.y());
  EXPECT_EQ(a.thermal.liquid_fraction.x(), b.thermal.liquid_fraction.x());
  EXPECT_EQ(a.elastic.thermal_strain.y(), b.elastic.thermal_strain.y());
  EXPECT_EQ(a.yield_stress.y(), b.yield_stress.y());
  EXPECT_EQ(d.mesh.file, e.mesh.file);
  EXPECT_EQ(d.mesh.parameters, e.mesh.parameters);
  EXPECT_EQ(d.blocks[0].plane, e.blocks[0].plane);
  EXPECT_EQ(d.thermal_bcs[0].value.y(), e.thermal_bcs[0].value.y());
  EXPECT_EQ(d.thermal_bcs[1].h.x(), e.thermal_bcs[1].h.x());
  EXPECT_EQ(d.mechanical_bcs[3].components, e.mechanical_bcs[3].components);
  EXPECT_EQ(d.time.target_dt.y(), e.time.target_dt.y());
  EXPECT_EQ(d.output.fields, e.output.fields);
  EXPECT_EQ(d.output.probes[0].end, e.output.probes[0].end);
  // And the echo of the echo is the same text: nothing drifts.
  std::string echo2 = describe_deck(e);
  EXPECT_EQ(echo.substr(echo.find('\n')), echo2.substr(echo2.find('\n')));
}

TEST(ValidateDeck, AcceptsMatchingGroupsAndRefusesMismatches) {
  const Deck d = parse_deck(good("weiner_boley.toml"));
  EXPECT_NO_THROW(validate_deck_against_mesh(d, weiner_boley_mesh()));

  // `plane` is a 2D option: on a hex mesh it is an error naming the block.
  std::string msg = message_of([&] { validate_deck_against_mesh(d, weiner_boley_mesh(CellKind::hex8)); });
  EXPECT_NE(msg.find("weiner_boley.toml:22:9: block[0].plane: applies to 2D meshes only"), std::string::npos) << msg;
  // The minimal deck leaves plane at its default and is fine in 3D.
  EXPECT_NO_THROW(validate_deck_against_mesh(parse_deck(good("minimal.toml")), weiner_boley_mesh(CellKind::hex8)));

  // A cell group the deck does not cover.
  Mesh two = weiner_boley_mesh();
  two.blocks.push_back(two.blocks[0]);
  two.blocks.back().name = "mold";
  msg = message_of([&] { validate_deck_against_mesh(d, two); });
  EXPECT_NE(msg.find("weiner_boley.toml:3:8: mesh.file: cell group 'mold' of the mesh has no [[block]]"),
            std::string::npos)
      << msg;

  // A flux needs facets: a point group is a node set only.
  const Deck flux = parse_deck(good("weiner_boley.toml"), {"thermal_bc[2].group=corner"});
  msg = message_of([&] { validate_deck_against_mesh(flux, weiner_boley_mesh()); });
  EXPECT_NE(msg.find("thermal_bc[2].group (from --set thermal_bc[2].group=corner): 'corner' is a node set only; a "
                     "flux condition needs a facet set"),
            std::string::npos)
      << msg;
  // ... while a temperature accepts any node set.
  EXPECT_NO_THROW(validate_deck_against_mesh(parse_deck(good("weiner_boley.toml"), {"thermal_bc[0].group=corner"}),
                                             weiner_boley_mesh()));
}

TEST(ParseDeck, SteelGradeThenExplicitKeysThenGeneratedTables) {
  const Deck d = parse_deck(good("steel.toml"));
  const MaterialConfig& m = d.materials[0];
  EXPECT_EQ(m.model, MaterialModel::steel);
  EXPECT_DOUBLE_EQ(m.steel.carbon, 0.3);                 // the deck's value beats the grade's
  EXPECT_DOUBLE_EQ(m.steel.liquid_yield_stress, 0.02e6);
  EXPECT_DOUBLE_EQ(m.thermal.solidus, 1411.79);          // from the grade
  EXPECT_DOUBLE_EQ(m.thermal.liquidus, 1500.7);
  EXPECT_TRUE(m.thermal.conductivity.is_constant());     // the user's table is kept ...
  EXPECT_DOUBLE_EQ(m.thermal.conductivity(1200.0), 30.0);
  EXPECT_FALSE(m.thermal.enthalpy.empty());              // ... and every other one generated
  EXPECT_TRUE(m.thermal.enthalpy.is_increasing());
  EXPECT_FALSE(m.elastic.youngs_modulus.empty());
  EXPECT_FALSE(m.elastic.thermal_strain.empty());
  EXPECT_FALSE(m.thermal.liquid_fraction.empty());
  EXPECT_GT(m.thermal.density, 0.0);
  EXPECT_TRUE(m.yield_stress.empty());

  // The echo of a steel deck reproduces the resolved tables.
  const fs::path again = fs::path(MENISCUS_BINARY_DIR) / "resolved_steel.toml";
  std::ofstream(again) << describe_deck(d);
  const Deck echoed = parse_deck(again);
  const MaterialConfig& e = echoed.materials[0];
  EXPECT_EQ(e.thermal.enthalpy.y(), m.thermal.enthalpy.y());
  EXPECT_EQ(e.elastic.youngs_modulus.y(), m.elastic.youngs_modulus.y());
  EXPECT_EQ(e.steel.carbon, m.steel.carbon);
}
