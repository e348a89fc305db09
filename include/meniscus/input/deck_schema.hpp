// SPDX-License-Identifier: MIT
// The input deck declared once: every key with its type, default, unit, allowed range or choices and doc string.
//
// One table drives everything a deck key needs: the parser reads types, defaults and ranges from it, the
// unknown-key check asks it which keys exist (and suggests the nearest one), `describe_deck` takes units from it
// and docs/deck.md is generated from it (a test keeps the two identical). This is the deal.II
// `declare_parameters` / serac Inlet idea reduced to a plain array of plain structs.
//
// Key paths are patterns: `material.*.density` (any material name), `block[].group` (every element of the
// [[block]] array), `mesh.parameters.*` (any name). Sections are listed too, so the docs can describe them and
// the unknown-key walk knows which tables and arrays of tables may appear.
#pragma once
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace meniscus {

enum class KeyType {
  section,            ///< a table: [mesh], [material.NAME], inline or header
  section_array,      ///< an array of tables: [[block]]
  string,             ///< "text"
  real,               ///< a number (an integer is accepted)
  integer,            ///< an integer
  boolean,            ///< true | false
  choice,             ///< one string of `choices`
  choice_list,        ///< an array of distinct strings of `choices`
  real_list,          ///< an array of numbers, strictly increasing
  point,              ///< [x, y] or [x, y, z] in metres (z = 0 when omitted)
  temperature_table,  ///< a number (a constant) or { T = [°C...], value = [...] }, T strictly increasing
  time_table,         ///< a number (a constant) or { t = [s...], value = [...] }, t strictly increasing
  point_list,         ///< an array of at least two points [[x, y], ...] in metres (a polyline)
};

enum class Need {
  optional,     ///< has a default (or, for tables, "not given" means something documented)
  required,     ///< always required
  conditional,  ///< required in some configurations, documented in `doc` and checked by the parser
};

/// Allowed interval for a number (or every value of a table or list). Open ends exclude the bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  bool unbounded() const { return lo == -std::numeric_limits<double>::infinity() && hi == -lo; }
  std::string str() const;  ///< "> 0", "(0, 1]", "≥ 1"
};

struct KeyDescriptor {
  std::string_view path;          ///< pattern: `time.end`, `material.*.density`, `block[].group`
  KeyType type = KeyType::real;
  Need need = Need::optional;
  std::string_view default_toml;  ///< the default as a TOML literal ("" = none)
  std::string_view unit;          ///< SI unit, temperatures °C ("" = dimensionless or not a number)
  Range range;                    ///< for numbers, tables (their values) and lists
  std::string_view choices;       ///< `|`-separated, for choice and choice_list
  std::string_view doc;           ///< one or two sentences for docs/deck.md
};

/// Which integration method (time.method) a key belongs to; the other method refuses it.
enum class KeyMethod { both, explicit_only, implicit_only };
KeyMethod key_method(std::string_view pattern);

/// Every key and section of the deck, in documentation order.
std::span<const KeyDescriptor> deck_schema();

/// The descriptor of an exact pattern (`block[].group`), or nullptr.
const KeyDescriptor* find_key(std::string_view pattern);

/// The descriptor a child `key` of the section with pattern `parent` ("" for the root) resolves to: the literal
/// child first, then the `*` wildcard. nullptr if the schema has neither.
const KeyDescriptor* find_child_key(std::string_view parent, std::string_view key);

/// The declared child keys of a section (their last path component), for "did you mean" suggestions.
std::string nearest_child_key(std::string_view parent, std::string_view key);

/// The reference part of docs/deck.md, generated from `deck_schema()` (one table per section).
std::string deck_reference_markdown();

/// Markers around the generated part of docs/deck.md.
inline constexpr std::string_view deck_reference_begin = "<!-- BEGIN GENERATED: deck_reference_markdown() -->";
inline constexpr std::string_view deck_reference_end = "<!-- END GENERATED -->";

}  // namespace meniscus
