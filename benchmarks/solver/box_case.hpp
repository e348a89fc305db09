// SPDX-License-Identifier: MIT
// The benchmark case: a structured box (make_box_mesh) of the Weiner–Boley elastic–perfectly-plastic material
// (`table1` of cases/weiner_boley_2d.toml, read through parse_deck so the benchmarks time the real property
// tables), chilled to 1000 °C on x = 0, symmetry on the other min faces, target_dt 1e-4 s with mass scaling.
// Cells are 0.1 mm (2D, 200×200) or 0.5 mm (3D, 40³): the sizes of the verification and mold runs. The steel
// variant takes `steel` of cases/billet.toml (Kozlowski III / Zhu δ / liquid, the paper's 0.27 %C grade): at
// 1000–1400 °C every point is austenite, so it times the Kozlowski III update with its local Newton.
#pragma once
#include <filesystem>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus::bench {

enum class BoxMaterial { table1, steel };

struct BoxCase {
  Deck deck;
  Mesh mesh;
};

/// 2D: n×n quad4 (generalized plane strain), 3D: n³ hex8. `initial` °C everywhere but the chill.
inline BoxCase make_box_case(int dim, Integration integration, int n, double initial = 1400.0,
                             BoxMaterial material = BoxMaterial::table1) {
  const std::filesystem::path cases = std::filesystem::path(MENISCUS_SOURCE_DIR) / "cases";
  const Deck wb = parse_deck(cases / "weiner_boley_2d.toml");
  const char* name = material == BoxMaterial::steel ? "steel" : "table1";
  BoxCase c;
  c.deck.file = "benchmark-box";
  c.deck.materials = {material == BoxMaterial::steel ? *parse_deck(cases / "billet.toml").find_material(name)
                                                     : *wb.find_material(name)};
  BlockConfig b;
  b.group = "body";
  b.material = name;
  b.integration = integration;
  b.plane = PlaneMode::generalized_plane_strain;
  c.deck.blocks = {b};
  c.deck.initial.temperature = initial;
  ThermalBc chill;
  chill.group = "xmin";
  chill.kind = ThermalBcKind::temperature;
  chill.value = Table1D(1000.0);
  c.deck.thermal_bcs = {chill};
  for (int d = 0; d < dim; ++d) {
    MechanicalBc bc;
    bc.group = d == 0 ? "xmin" : d == 1 ? "ymin" : "zmin";
    bc.kind = MechanicalBcKind::fixed;
    bc.components[d] = true;
    c.deck.mechanical_bcs.push_back(bc);
  }
  c.deck.time = wb.time;
  c.deck.time.end_time = 1e9;
  const double h = dim == 2 ? 1e-4 : 5e-4;
  BoxSpec s;
  s.dim = dim;
  s.cells = {n, n, n};
  s.length = {n * h, n * h, n * h};
  c.mesh = make_box_mesh(s);
  validate_deck_against_mesh(c.deck, c.mesh);
  return c;
}

}  // namespace meniscus::bench
