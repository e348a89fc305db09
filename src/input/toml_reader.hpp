// SPDX-License-Identifier: MIT
// Schema-driven reading of a parsed TOML tree (private to meniscus_input).
//
// A Section is one table of the deck with its concrete key path (`block[1]`) and schema pattern (`block[]`).
// Every getter looks the key's descriptor up in deck_schema(), converts and range-checks the value, fills the
// default when the key is absent, and throws InputError "file:line:col: key.path: what" otherwise. Nodes that
// came from a `--set` override carry the source path "--set key=value", which is what the message then names.
#pragma once
#include <toml++/toml.h>

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/core/table.hpp"
#include "meniscus/input/deck.hpp"
#include "meniscus/input/deck_schema.hpp"

namespace meniscus::input_detail {

/// Temperatures are in °C: none can be below absolute zero (a deck in Kelvin with a sign error, or a typo).
inline constexpr double absolute_zero = -273.15;

inline constexpr std::string_view override_source_prefix = "--set ";

struct Section {
  const toml::table* table = nullptr;  ///< nullptr: the section is absent (every key takes its default)
  const toml::node* anchor = nullptr;  ///< where "missing key" errors point: the table, or its parent
  std::string path;                    ///< concrete: "block[1]", "material.table1", "" for the root
  std::string pattern;                 ///< schema: "block[]", "material.*", ""
  std::string child(std::string_view key) const {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
};

class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// "file:line:col" or "file: --set arg".
  std::string where(const toml::node* at) const;
  SourceRef ref(const toml::node* at, std::string key) const;
  [[noreturn]] void fail(const toml::node* at, std::string_view key, std::string_view what) const;

  /// Every key of the tree is declared in the schema, with the right kind (table / array of tables / value).
  void check_keys(const toml::table& table, const std::string& pattern, const std::string& path) const;

  /// Fails at the first key of the tree that the schema marks `refused` (key_method), saying `why`.
  void refuse_keys(const toml::table& table, const std::string& pattern, const std::string& path, KeyMethod refused,
                   std::string_view why) const;

  /// A sub-section (table) of `s`; absent sections have table == nullptr.
  Section section(const Section& s, std::string_view key) const;
  /// The elements of an array of tables (empty when absent).
  std::vector<Section> section_array(const Section& s, std::string_view key) const;

  const toml::node* node(const Section& s, std::string_view key) const;
  const KeyDescriptor& descriptor(const Section& s, std::string_view key) const;
  bool has(const Section& s, std::string_view key) const { return node(s, key) != nullptr; }
  /// Throws "missing required key" at the section.
  [[noreturn]] void fail_missing(const Section& s, std::string_view key, std::string_view why = {}) const;
  /// Throws "... only applies to ..." at the key if it is present.
  void refuse(const Section& s, std::string_view key, std::string_view why) const;

  // Values: present → converted and checked; absent → the declared default; absent without one → fail_missing.
  double real(const Section& s, std::string_view key) const;
  int integer(const Section& s, std::string_view key) const;
  bool boolean(const Section& s, std::string_view key) const;
  std::string string(const Section& s, std::string_view key) const;
  std::string choice(const Section& s, std::string_view key) const;
  std::vector<std::string> choice_list(const Section& s, std::string_view key) const;
  std::vector<double> real_list(const Section& s, std::string_view key) const;
  std::array<double, 3> point(const Section& s, std::string_view key) const;
  std::vector<std::array<double, 3>> point_list(const Section& s, std::string_view key) const;
  Table1D table(const Section& s, std::string_view key) const;

  // Absent → nullopt (no default, no error).
  std::optional<double> optional_real(const Section& s, std::string_view key) const;
  std::optional<Table1D> optional_table(const Section& s, std::string_view key) const;

 private:
  /// The node for `key`, or a node holding its declared default, or nullptr.
  const toml::node* value_or_default(const Section& s, std::string_view key) const;

  double as_real(const toml::node& n, const std::string& key, const KeyDescriptor& d) const;
  Table1D as_table(const toml::node& n, const std::string& key, const KeyDescriptor& d) const;
  std::vector<double> as_numbers(const toml::node& n, const std::string& key, const Range& range) const;

  std::string file_;
  mutable std::deque<toml::table> defaults_;  ///< owns parsed default literals
};

/// Applies "key.path=value" overrides to the tree (see parse_deck.hpp). Throws InputError naming the argument.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, const TomlReader& reader);

/// Where every key of the tree was given (source_map.cpp), by concrete key path.
SourceMap map_sources(const toml::table& root, const TomlReader& reader);

/// "a string", "an integer", ... for "expected X, got Y" messages.
std::string_view describe_type(const toml::node& n);

}  // namespace meniscus::input_detail
