// SPDX-License-Identifier: MIT
// The good decks against the real mesh they name (meshes/weiner_boley_2d.geo, meshed by gmsh), and the
// group-related bad decks give the same messages against it as against the hand-built mesh of test_input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/input/mold_placement.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

namespace {

fs::path deck_path(const std::string& rel) { return fs::path(MENISCUS_SOURCE_DIR) / "tests/input" / rel; }

Mesh mesh_of(const Deck& d) { return read_mesh(d.mesh.file, MeshOptions{d.mesh.scale, d.mesh.parameters}); }

std::string expected_fragment(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line.substr(std::string("# expect: ").size());
}

}  // namespace

TEST(DeckWithMesh, GoodDecksMatchTheirMesh) {
  for (const char* name : {"good/minimal.toml", "good/weiner_boley.toml", "good/steel.toml"}) {
    SCOPED_TRACE(name);
    // A 1 mm strip (10 cells) keeps gmsh quick; the groups are the same at any length.
    const Deck d = parse_deck(deck_path(name), {"mesh.parameters.L=1e-3"});
    const Mesh m = mesh_of(d);
    EXPECT_EQ(m.num_cells(), 10);
    EXPECT_NO_THROW(validate_deck_against_mesh(d, m));
  }
}

TEST(DeckWithMesh, MoldStartingInsideTheStrandIsRefused) {
  // The funnel of cases/funnel_2d.toml with 1 mm less crown than its mesh was drawn for (a coarse mesh: the check
  // reads only the surface).
  const fs::path file = deck_path("mesh_bad/funnel_starts_inside_strand.toml");
  Deck d = parse_deck(file);
  const Mesh m = mesh_of(d);
  try {
    validate_deck_against_mesh(d, m);
    check_mold_placement(d, m);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.substr(0, file.string().size()), file.string());
    EXPECT_EQ(msg.substr(file.string().size(), expected_fragment(file).size()), expected_fragment(file)) << msg;
  }
  // The same deck with the mesh's crown passes.
  Deck good = parse_deck(file, {"contact[0].funnel.crown=0.025"});
  const Mesh gm = mesh_of(good);
  EXPECT_NO_THROW(validate_deck_against_mesh(good, gm));
  EXPECT_NO_THROW(check_mold_placement(good, gm));
}

TEST(DeckWithMesh, GroupErrorsAgainstTheRealMesh) {
  for (const char* name : {"bad/missing_mesh_group.toml", "bad/wrong_group_kind.toml", "bad/z_component_in_2d.toml",
                           "mesh_bad/symmetry_not_planar.toml"}) {
    SCOPED_TRACE(name);
    const fs::path file = deck_path(name);
    const Deck d = parse_deck(file, {"mesh.parameters.L=1e-3"});
    const Mesh m = mesh_of(d);
    try {
      validate_deck_against_mesh(d, m);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.substr(0, file.string().size()), file.string());
      EXPECT_EQ(msg.substr(file.string().size(), expected_fragment(file).size()), expected_fragment(file)) << msg;
    }
  }
}

TEST(DeckWithMesh, ATieOnASkewSymmetryPlaneIsRefused) {
  const fs::path file = deck_path("mesh_bad/tie_on_skew_plane.toml");
  Deck d = parse_deck(file);
  const Mesh m = mesh_of(d);
  try {
    validate_deck_against_mesh(d, m);
    check_mold_placement(d, m);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.substr(0, file.string().size()), file.string());
    EXPECT_EQ(msg.substr(file.string().size(), expected_fragment(file).size()), expected_fragment(file)) << msg;
    EXPECT_NE(msg.find("skew symmetry plane 'sym_2'"), std::string::npos) << msg;
  }
}
