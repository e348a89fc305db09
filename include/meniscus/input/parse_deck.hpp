// SPDX-License-Identifier: MIT
// Reading, checking and echoing an input deck. Everything here runs before any solver object exists.
//
// parse_deck reads the TOML file, applies `--set key=value` overrides to the TOML tree, checks every key against
// the schema (deck_schema.hpp: unknown keys, types, ranges, choices, required keys, strictly increasing tables)
// and returns plain structs with every default filled in and every property table built (enthalpy from cp and
// latent heat, liquid fraction, thermal strain; steel tables from the steel specification). Any problem throws
// InputError with the message
//     path/to/deck.toml:LINE:COL: key.path: what is wrong (expected ..., got ...)
// or, for a value that came from an override,
//     path/to/deck.toml: --set key=value: key.path: what is wrong
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

/// Parses and validates a deck. `overrides` are "key.path=value" strings, e.g. "time.end=5",
/// "material.table1.density=7000", "block[0].integration=full" (a value that is not valid TOML is a string).
/// Throws InputError.
Deck parse_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// Checks the deck's group names against a mesh: blocks need cell groups, flux/convection/pressure need facet
/// sets, temperature/fixed/displacement/velocity/tie accept any node set; every cell group has a block; `plane`
/// only on 2D meshes; no z component on 2D meshes. Throws InputError naming the deck file, line and key.
void validate_deck_against_mesh(const Deck& deck, const Mesh& mesh);

/// The resolved deck as TOML (every value, defaults included, units in comments), written by a run to
/// DIR/deck.resolved.toml. Parsing it again gives the same Deck. `written_to`: the folder the text will be
/// written to; a non-empty one makes mesh.file relative to it, so that the file is a valid deck where it lies.
std::string describe_deck(const Deck& deck, const std::filesystem::path& written_to = {});

}  // namespace meniscus
