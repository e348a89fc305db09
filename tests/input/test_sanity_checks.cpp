// SPDX-License-Identifier: MIT
// The physical sanity warnings of a parsed deck (input/sanity_checks.hpp): each fires on the mistake it names,
// points at the key, and stays silent on the shipped decks' values. The refusals are bad decks (tests/input/bad).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meniscus/input/parse_deck.hpp"
#include "meniscus/input/sanity_checks.hpp"
#include "meniscus/material/steel_solidification.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

namespace {

fs::path good(const char* name) { return fs::path(MENISCUS_SOURCE_DIR) / "tests/input/good" / name; }

/// The one warning that contains `text`, or "" (and a failure) when there is none or several.
std::string the_warning(const std::vector<std::string>& warnings, const std::string& text) {
  std::string found;
  int n = 0;
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) found = w, ++n;
  EXPECT_EQ(n, 1) << "warnings with '" << text << "': " << n;
  return found;
}

}  // namespace

TEST(SanityWarnings, PlausibleDecksAreSilent) {
  for (const char* name : {"minimal.toml", "weiner_boley.toml", "steel.toml"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(parse_deck(good(name)).warnings.empty());
  }
}

TEST(SanityWarnings, ADeckInKelvinNamesTheKeyAndTheCause) {
  const Deck d = parse_deck(good("minimal.toml"), {"material.plate.solidus=1785", "material.plate.liquidus=1790",
                                                   "initial.temperature=1800", "thermal_bc[0].value=300"});
  const std::string w = the_warning(d.warnings, "material.plate.solidus");
  EXPECT_NE(w.find("minimal.toml: --set material.plate.solidus=1785: material.plate.solidus: solidus 1785 °C is above "
                   "the liquidus of any steel"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("is this deck in Kelvin?"), std::string::npos) << w;
  the_warning(d.warnings, "material.plate.liquidus");
}

TEST(SanityWarnings, AnImplausibleTemperatureIsWarnedAtItsKey) {
  const Deck d = parse_deck(good("minimal.toml"), {"initial.temperature=1e5"});
  const std::string w = the_warning(d.warnings, "initial.temperature");
  EXPECT_NE(w.find("100000 °C is 98505.55 °C above the highest liquidus (1494.45 °C)"), std::string::npos) << w;
  // A casting superheat (1550 °C over a 1494 °C liquidus) is not.
  EXPECT_TRUE(parse_deck(good("minimal.toml"), {"initial.temperature=1550"}).warnings.empty());
}

TEST(SanityWarnings, ASteelWhoseCarbonDoesNotMatchItsSolidusAndLiquidus) {
  // The paper's grade fixes 1411.79 / 1500.7 °C; 0.8 %C has a liquidus of 1536 − 78·0.8 − 7.6·0.34 − 4.9·1.52
  // − 34.4·0.015 − 38·0.012 = 1462.596 °C.
  const Deck d = parse_deck(good("steel.toml"), {"material.shell.carbon=0.8"});
  const std::string w = the_warning(d.warnings, "material.shell.carbon");
  EXPECT_NE(w.find("0.8 %C gives a liquidus of 1462.6 °C (Won & Thomas 2001), 38.1 °C below the material's 1500.7 °C"),
            std::string::npos)
      << w;
  // steel.toml's own 0.3 %C with the grade's temperatures is within the relation's 10 °C.
  EXPECT_TRUE(parse_deck(good("steel.toml")).warnings.empty());
}

TEST(SteelByComposition, SolidusAndLiquidusFollowTheCompositionWhenNotGiven) {
  // A grade without published temperatures: the deck's carbon replaces the grade's, the rest is the grade's.
  const Deck d = parse_deck(good("steel.toml"), {"material.shell.grade=low_carbon", "material.shell.carbon=0.06"});
  const MaterialConfig& m = d.materials[0];
  const SteelComposition c{0.06, 0.25, 0.02, 0.012, 0.010};
  EXPECT_DOUBLE_EQ(m.thermal.liquidus, won_thomas_liquidus(c));
  EXPECT_DOUBLE_EQ(m.thermal.solidus, won_thomas_solidus(c, 10.0));
  EXPECT_TRUE(d.warnings.empty());
  // The resolved deck carries the composition and the computed temperatures, and parses back to the same values.
  const fs::path again = fs::path(MENISCUS_BINARY_DIR) / "resolved_low_carbon.toml";
  std::ofstream(again) << describe_deck(d);
  const Deck back = parse_deck(again);  // kept: a reference into a temporary deck would dangle
  const MaterialConfig& e = back.materials[0];
  EXPECT_EQ(e.thermal.solidus, m.thermal.solidus);
  EXPECT_EQ(e.steel.manganese, 0.25);
}

TEST(SanityWarnings, AMeshOutsideMillimetresToMetres) {
  const Deck d = parse_deck(good("minimal.toml"), {"mesh.scale=1000"});
  Mesh m;
  m.coordinates = {0, 0, 0, 30.0, 0.1, 0};  // the 30 mm slab drawn in mm and scaled by 1000: 30 m
  const auto w = check_mesh_sanity(d, m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("mesh.scale: the mesh is 30 m across (after mesh.scale = 1000): larger than any strand "
                      "section; drawn in mm? set mesh.scale = 1e-3"),
            std::string::npos)
      << w[0];
  m.coordinates = {0, 0, 0, 0.03, 1e-4, 0};
  EXPECT_TRUE(check_mesh_sanity(d, m).empty());
  m.coordinates = {0, 0, 0, 3e-5, 1e-7, 0};
  ASSERT_EQ(check_mesh_sanity(d, m).size(), 1u);
  EXPECT_NE(check_mesh_sanity(d, m)[0].find("smaller than a millimetre"), std::string::npos);
}
