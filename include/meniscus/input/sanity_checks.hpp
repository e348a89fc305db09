// SPDX-License-Identifier: MIT
// Physical sanity of a case at set-up, before any solver object: what a deck cannot mean is refused (InputError,
// exit 2), what is implausible is warned about with the key and the likely cause. `meniscus check` and
// `meniscus run` make the same checks. Deck-syntax checks are the parser's (parse_deck.hpp); these look at
// values that are well-formed but physically wrong:
//   refused  a target step above a tenth of the run (mass scaling would make inertia dominate; checked here),
//            temperatures below absolute zero (checked by the parser, at the key), a strand that starts
//            inside a mold (input/mold_placement.hpp, which needs the mold geometry);
//   warned   temperatures no steel reaches (a deck in Kelvin), a steel whose carbon does not match its
//            solidus and liquidus, a mesh extent outside millimetres to metres (a drawing in mm without
//            mesh.scale), a mold far from its strand surface (mold_placement.hpp).
// Each warning is one line "file:line:col: key: what (likely cause)", printed on stderr by the CLI and
// recorded in summary.json.
#pragma once
#include <string>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

/// Hotter than any steel's liquidus (pure iron melts at 1538 °C); a solidus or liquidus above it suggests Kelvin.
inline constexpr double hottest_plausible_liquidus = 1600.0;  // °C
/// Superheat above the highest liquidus beyond which a temperature is implausible for casting.
inline constexpr double largest_plausible_superheat = 300.0;  // °C
/// A steel's liquidus from its composition (Won & Thomas) farther than this from the given one is warned about.
inline constexpr double liquidus_tolerance = 10.0;  // °C
/// Largest extent of a plausible mesh, and smallest (metres).
inline constexpr double largest_plausible_extent = 10.0, smallest_plausible_extent = 1e-3;  // m

/// Deck-only checks; throws InputError for a refusal, returns the warnings.
std::vector<std::string> check_deck_sanity(const Deck& deck);

/// The mesh extent (its bounding box) against millimetres to metres; returns the warnings.
std::vector<std::string> check_mesh_sanity(const Deck& deck, const Mesh& mesh);

}  // namespace meniscus
