// SPDX-License-Identifier: MIT
// Named plain-carbon grades: compositions of the steels continuous casters commonly cast, one per carbon class.
// The solidus and liquidus follow from the composition (steel_solidification.hpp), except for the paper's own
// steel, whose published values are kept.
//
// Classes by carbon (wt%): ultra-low (< 0.01, interstitial-free sheet), low (≈ 0.02–0.08, δ-ferrite solidifying,
// below the peritectic range), peritectic (≈ 0.09–0.17, where δ turns into austenite during solidification and
// shells form unevenly), medium (≈ 0.25–0.5) and high (≈ 0.6–1.0, primary austenite). The manganese, silicon,
// phosphorus and sulfur levels are typical of each class, not of one producer's specification.
#include <array>
#include <string>
#include <string_view>

#include "meniscus/material/steel_properties.hpp"

namespace meniscus {
namespace {

struct Grade {
  std::string_view name;
  double carbon, manganese, silicon, phosphorus, sulfur;  // wt%
};

constexpr std::array<Grade, 6> grades{{
    {"paper_0.27C", 0.27, 1.52, 0.34, 0.015, 0.012},  // Koric, Hibbeler & Thomas (2009); Mn–S as guessed for it
    {"ultra_low_carbon", 0.003, 0.12, 0.01, 0.010, 0.008},
    {"low_carbon", 0.05, 0.25, 0.02, 0.012, 0.010},
    {"peritectic", 0.12, 1.00, 0.25, 0.015, 0.008},
    {"medium_carbon", 0.40, 0.75, 0.25, 0.015, 0.010},
    {"high_carbon", 0.80, 0.70, 0.25, 0.012, 0.008},
}};

}  // namespace

bool apply_steel_grade(std::string_view name, MaterialConfig& m) {
  for (const Grade& g : grades) {
    if (g.name != name) continue;
    m.model = MaterialModel::steel;
    m.steel.carbon = g.carbon;
    m.steel.manganese = g.manganese;
    m.steel.silicon = g.silicon;
    m.steel.phosphorus = g.phosphorus;
    m.steel.sulfur = g.sulfur;
    m.thermal.density = steel_density_default;
    m.thermal.latent_heat = steel_latent_heat;
    if (name == "paper_0.27C") {  // the paper's values, not the relation's (1503.9 / 1424.5 °C)
      m.thermal.liquidus = 1500.7;
      m.thermal.solidus = 1411.79;
    }
    return true;
  }
  return false;
}

std::string steel_grade_names() {
  std::string s;
  for (const Grade& g : grades) s += (s.empty() ? "" : ", ") + std::string(g.name);
  return s;
}

}  // namespace meniscus
