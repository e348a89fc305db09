// SPDX-License-Identifier: MIT
// Every deck in tests/input/bad/ must be refused with InputError, and the message must name the file, the line
// and column (or the --set argument) and the key path. Each deck states what it expects on its first lines:
//     # expect: :LINE:COL: key.path: message start        (the text right after the file path)
//     # set: key=value                                       (optional, repeatable: --set overrides)
// Decks that parse are then checked against a mesh with the groups of meshes/weiner_boley_2d.geo, so missing
// mesh groups are covered too. `meniscus check` runs the same decks for the exit-code test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

namespace {

struct BadDeck {
  fs::path file;
  std::string expect;
  std::vector<std::string> overrides;
};

BadDeck read_header(const fs::path& file) {
  BadDeck b{file, {}, {}};
  std::ifstream in(file);
  for (std::string line; std::getline(in, line) && line.starts_with("#");) {
    if (line.starts_with("# expect: ")) b.expect = line.substr(10);
    if (line.starts_with("# set: ")) b.overrides.push_back(line.substr(7));
  }
  return b;
}

Mesh weiner_boley_groups() {
  Mesh m;
  m.kind = CellKind::quad4;
  m.coordinates.assign(12, 0.0);
  m.blocks.push_back(CellBlock{"slab", 0, {0, 1, 2, 3}, {1}});
  for (const char* name : {"chill", "liquid_side", "bottom", "top"}) {
    m.facet_sets.push_back(FacetSet{name, {0, 1}, {0}});
    m.node_sets.push_back(NodeSet{name, {0, 1}});
  }
  return m;
}

std::vector<fs::path> bad_decks() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(MENISCUS_SOURCE_DIR) / "tests/input/bad"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(BadDecks, EachClassOfBadInputIsRefusedWithFileLineAndKey) {
  const auto files = bad_decks();
  ASSERT_GE(files.size(), 20u);
  const Mesh mesh = weiner_boley_groups();
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const BadDeck b = read_header(file);
    ASSERT_FALSE(b.expect.empty()) << "no '# expect:' line";
    std::string msg;
    try {
      const Deck d = parse_deck(file, b.overrides);
      validate_deck_against_mesh(d, mesh);
    } catch (const InputError& e) {
      msg = e.what();
    }
    ASSERT_FALSE(msg.empty()) << "accepted";
    // "<file>" + ":LINE:COL: key: ..." or ": --set k=v: key: ..."
    EXPECT_TRUE(msg.starts_with(file.string())) << msg;
    EXPECT_EQ(msg.substr(file.string().size(), b.expect.size()), b.expect) << msg;
  }
}

TEST(BadDecks, MissingDeckFileAndMalformedOverride) {
  const fs::path nowhere = fs::path(MENISCUS_SOURCE_DIR) / "tests/input/bad/no_such_deck.toml";
  EXPECT_THROW(parse_deck(nowhere), InputError);
  const fs::path good = fs::path(MENISCUS_SOURCE_DIR) / "tests/input/good/minimal.toml";
  for (const char* arg : {"time.end", "=5", "block[x].group=a", "block.group=a", "time=5", "material.nope.density=1"}) {
    SCOPED_TRACE(arg);
    try {
      parse_deck(good, {arg});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("minimal.toml: --set ") + arg + ": "), std::string::npos)
          << e.what();
    }
  }
}
