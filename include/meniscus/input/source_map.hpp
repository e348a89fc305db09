// SPDX-License-Identifier: MIT
// Where each value of a deck was given: a line and column of the deck file, or a `--set` argument.
//
// parse_deck records every key of the TOML tree it read (after the overrides), by its concrete key path:
// "time.end", "contact[0].mold", "material.steel.solidus", "output.times[2]". Checks made after parsing (the
// physical sanity checks, the restart checks) name their key with it, as the parser's own messages do.
#pragma once
#include <map>
#include <string>

#include "meniscus/core/source_ref.hpp"

namespace meniscus {

struct SourceMap {
  std::string file;                         ///< the deck file
  std::map<std::string, SourceRef> given;  ///< every key the deck (or --set) gives, by concrete path

  bool has(const std::string& key) const { return given.count(key) > 0; }
  /// The key's location; a key that was not given is named with the deck file alone ("deck.toml: time.end").
  SourceRef at(const std::string& key) const {
    const auto it = given.find(key);
    return it != given.end() ? it->second : SourceRef{file, 0, 0, key};
  }
};

}  // namespace meniscus
