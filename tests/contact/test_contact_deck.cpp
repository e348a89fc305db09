// SPDX-License-Identifier: MIT
// [[contact]] and the ferrostatic convenience in the deck: cases/billet.toml parses into the values it states, the
// ferrostatic table is p = ρ g V_c t, and mistakes name their key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <variant>

#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace meniscus {
namespace {

TEST(ContactDeck, BilletCaseParses) {
  const Deck d = parse_deck(MENISCUS_SOURCE_DIR "/cases/billet.toml");
  ASSERT_EQ(d.contacts.size(), 1u);
  const ContactConfig& c = d.contacts[0];
  EXPECT_EQ(c.group, "mold_side");
  // The rounded square mold, tapered about the axis (it replaced a 93-point polyline with 1° chords).
  ASSERT_TRUE(std::holds_alternative<RectangleMold>(c.profile));
  const RectangleMold& r = std::get<RectangleMold>(c.profile);
  EXPECT_DOUBLE_EQ(r.half_width_x, 0.06);
  EXPECT_DOUBLE_EQ(r.half_width_y, 0.06);
  EXPECT_DOUBLE_EQ(r.corner_radius, 0.004);
  EXPECT_DOUBLE_EQ(r.taper, 0.00785);
  EXPECT_TRUE(c.mold.empty());
  EXPECT_DOUBLE_EQ(c.friction, 0.1);
  EXPECT_DOUBLE_EQ(c.mold_temperature(10.0), 150.0);
  EXPECT_DOUBLE_EQ(c.critical_gap, 1e-4);
  // The ferrostatic load is a pressure table: ρ_l g V_c t = 7096 × 9.81 × 0.71 m = 0.049 MPa at mold exit.
  const MechanicalBc* ferro = nullptr;
  for (const auto& bc : d.mechanical_bcs)
    if (bc.group == "liquid_side") ferro = &bc;
  ASSERT_NE(ferro, nullptr);
  EXPECT_EQ(ferro->kind, MechanicalBcKind::pressure);
  EXPECT_NEAR(ferro->value(17.0), 7096.0 * 9.81 * 0.041666667 * 17.0, 1e-6);
  EXPECT_NEAR(ferro->value(0.0), 0.0, 1e-12);
  EXPECT_NEAR(ferro->value(17.0) * 1e-6, 0.049, 0.001);
}

std::string deck_with(const std::string& extra) {
  const auto dir = std::filesystem::temp_directory_path() / "meniscus_contact_deck";
  std::filesystem::create_directories(dir);
  const auto file = dir / "deck.toml";
  std::ofstream(file) << "[mesh]\nfile = \"" MENISCUS_SOURCE_DIR "/meshes/unit_square.geo\"\n"
                      << "[material.m]\nmodel = \"steel\"\ngrade = \"paper_0.27C\"\n"
                      << "[[block]]\ngroup = \"body\"\nmaterial = \"m\"\n[time]\nend = 1.0\n"
                      << extra;
  return file.string();
}

TEST(ContactDeck, DefaultsAndErrorsNameTheirKey) {
  const Deck d = parse_deck(deck_with("[[contact]]\ngroup = \"xmax\"\nmold = [[1.0, -1.0], [1.0, 2.0]]\n"));
  ASSERT_EQ(d.contacts.size(), 1u);
  const ContactConfig defaults;
  EXPECT_EQ(d.contacts[0].friction, defaults.friction);
  EXPECT_EQ(d.contacts[0].penalty_scale, defaults.penalty_scale);
  EXPECT_EQ(d.contacts[0].critical_gap, defaults.critical_gap);
  EXPECT_EQ(d.contacts[0].mold_temperature(0.0), defaults.mold_temperature(0.0));
  EXPECT_EQ(d.contacts[0].strand_emissivity, defaults.strand_emissivity);
  EXPECT_TRUE(d.contacts[0].gas_conductivity.empty());
  auto message = [](const std::string& file) {
    try {
      parse_deck(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(deck_with("[[contact]]\ngroup = \"xmax\"\nmold = [[1.0, -1.0]]\n")).find("contact[0].mold"),
            std::string::npos);
  EXPECT_NE(message(deck_with("[[contact]]\ngroup = \"xmax\"\nmold = [[1.0, -1.0], [1.0, 2.0]]\ntaper = 0.01\n"))
                .find("casting_speed"),
            std::string::npos);
  EXPECT_NE(message(deck_with("[[mechanical_bc]]\ngroup = \"xmin\"\ntype = \"ferrostatic\"\ncasting_speed = 0.04\n"))
                .find("liquid_density"),
            std::string::npos);
  EXPECT_NE(message(deck_with("[[mechanical_bc]]\ngroup = \"xmin\"\ntype = \"pressure\"\nvalue = 1.0\n"
                              "casting_speed = 0.04\n"))
                .find("only applies to type = \"ferrostatic\""),
            std::string::npos);
}

}  // namespace
}  // namespace meniscus
