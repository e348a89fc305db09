// SPDX-License-Identifier: MIT
// Fuzz harness: deck reader and validator. TOML text in; InputError, or a Deck whose echo (describe_deck) parses
// back to the same echo and that validates against its mesh or throws InputError.
//
// The text is parsed as if it were tests/input/good/fuzz.toml, so that the seeds' "../../../meshes/…" resolve.
// Meshes are read once per path (default parameters and scale: validation looks at group names and the
// dimension only) so that the harness stays fast; a mesh that gmsh cannot read is skipped, the mesh harness
// covers that.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "fuzz_support.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"

namespace {

using namespace meniscus;

const Mesh* mesh_for(const std::filesystem::path& file) {
  static std::map<std::string, std::optional<Mesh>> cache;
  const std::string key = file.lexically_normal().string();
  auto it = cache.find(key);
  if (it == cache.end()) {
    std::optional<Mesh> m;
    if (cache.size() < 16) try {
        m = read_mesh(file);
      } catch (const InputError&) {
      }
    it = cache.emplace(key, std::move(m)).first;
  }
  return it->second ? &*it->second : nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  meniscus::fuzz::init_mpi();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = meniscus::fuzz::source_dir() / "tests/input/good/fuzz.toml";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Deck deck;
  try {
    deck = parse_deck_text(text, file);
  } catch (const InputError&) {
    return 0;  // the expected answer to bad input
  }
  // A valid deck: its echo is a deck that gives the same echo.
  const std::string echo = describe_deck(deck);
  std::string again;
  try {
    again = describe_deck(parse_deck_text(echo, file));
  } catch (const InputError& e) {
    meniscus::fuzz::broken(std::string("the echo of a valid deck does not parse: ") + e.what());
  }
  if (again != echo) meniscus::fuzz::broken("echo → parse → echo changed the deck at " + meniscus::fuzz::first_difference(echo, again));
  if (const Mesh* mesh = mesh_for(deck.mesh.file)) try {
      validate_deck_against_mesh(deck, *mesh);
    } catch (const InputError&) {
    }
  return 0;
}
