// SPDX-License-Identifier: MIT
// Everything before the first solver object: parse and validate the deck, read and check the mesh, validate the
// deck's groups against it, and the physical sanity checks (input/sanity_checks.hpp, input/mold_placement.hpp;
// their warnings and notes land in deck.warnings / deck.notes). Any problem is an InputError here, before an
// output folder exists.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct Case {
  Deck deck;
  Mesh mesh;
};

Case load_case(const std::filesystem::path& deck_file, const std::vector<std::string>& overrides = {});

}  // namespace meniscus
