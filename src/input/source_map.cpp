// SPDX-License-Identifier: MIT
// The source map of a parsed deck (source_map.hpp): one walk over the TOML tree after the overrides, recording
// each node's deck line and column, or the `--set` argument it came from.
#include <fmt/format.h>

#include "toml_reader.hpp"

namespace meniscus::input_detail {
namespace {

SourceRef locate(const toml::node& n, const std::string& key, const std::string& file) {
  SourceRef r{file, 0, 0, key};
  const auto& src = n.source();
  if (src.path && src.path->starts_with(override_source_prefix)) {
    r.file = fmt::format("{}: {}", file, *src.path);  // "deck.toml: --set time.end=3"
    return r;
  }
  r.line = std::max<int>(1, static_cast<int>(src.begin.line));
  r.column = std::max<int>(1, static_cast<int>(src.begin.column));
  return r;
}

void walk(const toml::node& n, const std::string& key, const std::string& file, SourceMap& map) {
  if (!key.empty()) map.given[key] = locate(n, key, file);
  if (const toml::table* t = n.as_table()) {
    for (const auto& [k, child] : *t) walk(child, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), file, map);
  } else if (const toml::array* a = n.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) walk((*a)[i], fmt::format("{}[{}]", key, i), file, map);
  }
}

}  // namespace

SourceMap map_sources(const toml::table& root, const TomlReader& reader) {
  SourceMap map;
  map.file = reader.file();
  walk(root, "", reader.file(), map);
  return map;
}

}  // namespace meniscus::input_detail
