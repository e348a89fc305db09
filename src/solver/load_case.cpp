// SPDX-License-Identifier: MIT
#include "meniscus/solver/load_case.hpp"

#include "meniscus/input/mold_placement.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/input/sanity_checks.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"
#include "meniscus/mesh/mesh_checks.hpp"

namespace meniscus {

Case load_case(const std::filesystem::path& deck_file, const std::vector<std::string>& overrides) {
  Case c;
  c.deck = parse_deck(deck_file, overrides);
  MeshOptions opt;
  opt.scale = c.deck.mesh.scale;
  opt.parameters = c.deck.mesh.parameters;
  try {
    c.mesh = read_mesh(c.deck.mesh.file, opt);
  } catch (const InputError& e) {
    throw InputError(c.deck.mesh.where.str() + ": " + e.what());
  }
  check_cells(c.mesh);
  validate_deck_against_mesh(c.deck, c.mesh);
  for (std::string& w : check_mesh_sanity(c.deck, c.mesh)) c.deck.warnings.push_back(std::move(w));
  for (std::string& w : check_mold_placement(c.deck, c.mesh)) c.deck.warnings.push_back(std::move(w));
  return c;
}

}  // namespace meniscus
