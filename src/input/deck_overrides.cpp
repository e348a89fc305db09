// SPDX-License-Identifier: MIT
// `--set key.path=value` overrides, applied to the TOML tree before any validation.
//
// The key path uses the deck's own names: `time.end`, `material.table1.density`, `block[0].integration`,
// `mesh.parameters.h`. It must name a declared key (not a section); an index must name an existing element of an
// array of tables and a named table (`material.NAME`) must exist, while a fixed section such as [time] is
// created when the deck lacks it. The value is parsed as a TOML value (`5`, `"full"`, `[1.0, 2.0]`,
// `{ T = [0, 1], value = [1, 2] }`); text that is not valid TOML is taken as a string, so `integration=full`
// works. Every node parsed from an override carries the source path "--set key=value", so a later range or
// type error names the argument instead of a deck line.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "meniscus/core/error.hpp"
#include "toml_reader.hpp"

namespace meniscus::input_detail {
namespace {

struct PathStep {
  std::string name;
  long index = -1;  ///< ≥ 0 for name[index]
};

[[noreturn]] void bad(const TomlReader& r, const std::string& arg, std::string_view what) {
  throw InputError(fmt::format("{}: --set {}: {}", r.file(), arg, what));
}

std::vector<PathStep> split_path(const TomlReader& r, const std::string& arg, std::string_view key) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i <= key.size()) {
    const std::size_t dot = std::min(key.find('.', i), key.size());
    std::string_view part = key.substr(i, dot - i);
    PathStep s;
    if (const auto open = part.find('['); open != std::string_view::npos) {
      if (!part.ends_with(']')) bad(r, arg, fmt::format("malformed index in '{}'", part));
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        bad(r, arg, fmt::format("malformed index in '{}' (expected name[0], name[1], ...)", part));
      s.index = std::stol(std::string(digits));
      part = part.substr(0, open);
    }
    if (part.empty()) bad(r, arg, fmt::format("empty key name in '{}'", key));
    // A TOML bare key, as every deck key is: anything else (a quoted name, invalid UTF-8) would not survive the
    // deck's echo (describe_deck writes bare keys).
    const auto bare = [](char c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    };
    if (!std::all_of(part.begin(), part.end(), bare))
      bad(r, arg, fmt::format("'{}' is not a key name (letters, digits, '_' and '-')", part));
    s.name = std::string(part);
    steps.push_back(std::move(s));
    i = dot + 1;
  }
  return steps;
}

/// `text` as a TOML basic string: quotes and backslashes escaped, control characters as \uXXXX (TOML forbids
/// them raw in a string).
std::string toml_string_literal(std::string_view text) {
  std::string s = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      s += fmt::format("\\u{:04X}", u);
      continue;
    }
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

void apply_override(toml::table& root, const std::string& arg, const TomlReader& r) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) bad(r, arg, "expected key.path=value");
  const std::string key = arg.substr(0, eq);
  const std::string text = arg.substr(eq + 1);
  const std::vector<PathStep> steps = split_path(r, arg, key);

  toml::table* cur = &root;
  std::string pattern, path;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PathStep& s = steps[i];
    const bool last = i + 1 == steps.size();
    path = path.empty() ? s.name : path + "." + s.name;
    const KeyDescriptor* d = find_child_key(pattern, s.name);
    if (!d) {
      const std::string near = nearest_child_key(pattern, s.name);
      bad(r, arg, near.empty() ? fmt::format("{}: unknown key", path)
                               : fmt::format("{}: unknown key (did you mean '{}'?)", path, near));
    }
    const bool is_section = d->type == KeyType::section || d->type == KeyType::section_array;
    if (last) {
      if (is_section) bad(r, arg, fmt::format("{}: is a section; --set sets one value", path));
      if (s.index >= 0) bad(r, arg, fmt::format("{}: is not an array of tables", path));
      toml::table parsed;
      try {
        parsed = toml::parse(fmt::format("v = {}", text), "--set " + arg);
      } catch (const toml::parse_error&) {
        try {  // not a TOML value: the text as a string (an enum, a name)
          parsed = toml::parse(fmt::format("v = {}", toml_string_literal(text)), "--set " + arg);
        } catch (const toml::parse_error& e) {  // not even that, e.g. invalid UTF-8
          bad(r, arg, fmt::format("{}: the value is neither TOML nor text ({})", path, e.description()));
        }
      }
      cur->insert_or_assign(s.name, std::move(*parsed.get("v")));
      return;
    }
    if (!is_section) bad(r, arg, fmt::format("{}: is a value, not a section", path));
    toml::node* n = cur->get(s.name);
    if (d->type == KeyType::section_array) {
      if (s.index < 0) bad(r, arg, fmt::format("{}: is an array of tables; name one element, {}[0]", path, s.name));
      auto* a = n ? n->as_array() : nullptr;
      const long size = a ? static_cast<long>(a->size()) : 0;
      if (s.index >= size)
        bad(r, arg, fmt::format("{}[{}]: the deck has {} [[{}]] table{}", path, s.index, size, path,
                                size == 1 ? "" : "s"));
      cur = (*a)[static_cast<std::size_t>(s.index)].as_table();
      if (!cur) bad(r, arg, fmt::format("{}[{}]: is not a table", path, s.index));
      path += fmt::format("[{}]", s.index);
      pattern = std::string(d->path) + "[]";
      continue;
    }
    if (s.index >= 0) bad(r, arg, fmt::format("{}: is not an array of tables", path));
    if (!n) {
      // A named table ([material.NAME]) must exist; a fixed section ([time]) is created.
      if (d->path.ends_with("*")) bad(r, arg, fmt::format("{}: the deck has no [{}]", path, path));
      n = cur->insert_or_assign(s.name, toml::table{}).first->second.as_table();
    }
    cur = n->as_table();
    if (!cur) bad(r, arg, fmt::format("{}: the deck's {} is not a table", path, path));
    pattern = std::string(d->path);
  }
}

}  // namespace

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, const TomlReader& reader) {
  for (const auto& arg : overrides) apply_override(root, arg, reader);
}

}  // namespace meniscus::input_detail
