// SPDX-License-Identifier: MIT
// Where a value of the input deck came from, so that an error found later (a missing mesh group, say) still
// names the file, the line and the key.
#pragma once
#include <string>

namespace meniscus {

/// "cases/x.toml:12:3: block[1].group". line = 0: the key was not given in the deck (a default), or came from an
/// override, whose text is then part of `key`.
struct SourceRef {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< dotted key path, arrays as name[i] (0-based)
  std::string str() const {
    if (line <= 0) return file + ": " + key;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key;
  }
};

}  // namespace meniscus
