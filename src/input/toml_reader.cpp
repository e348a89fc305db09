// SPDX-License-Identifier: MIT
// Schema-driven conversion of TOML nodes: types, ranges, choices, defaults, unknown keys (see toml_reader.hpp).
#include "toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "meniscus/core/error.hpp"

namespace meniscus::input_detail {
namespace {

bool is_number(const toml::node& n) { return n.is_integer() || n.is_floating_point(); }

double number(const toml::node& n) {
  return n.is_integer() ? static_cast<double>(*n.value<std::int64_t>()) : *n.value<double>();
}

std::vector<std::string_view> split_choices(std::string_view c) {
  std::vector<std::string_view> out;
  while (!c.empty()) {
    const auto bar = c.find('|');
    out.push_back(c.substr(0, bar));
    c = bar == std::string_view::npos ? std::string_view{} : c.substr(bar + 1);
  }
  return out;
}

std::string choices_text(std::string_view c) {
  std::string s;
  for (auto v : split_choices(c)) s += (s.empty() ? "" : ", ") + std::string(v);
  return s;
}

/// "must be > 0", "must be in (0, 1]".
std::string must_be(const Range& r) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const bool interval = r.lo != -inf && r.hi != inf;
  return fmt::format("must be {}{}", interval ? "in " : "", r.str());
}

bool is_array_of_tables(const toml::node& n) {
  const auto* a = n.as_array();
  if (!a) return false;
  return std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); });
}

}  // namespace

std::string_view describe_type(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

std::string TomlReader::where(const toml::node* at) const {
  if (!at) return file_;
  const auto& src = at->source();
  if (src.path && src.path->starts_with(override_source_prefix)) return fmt::format("{}: {}", file_, *src.path);
  return fmt::format("{}:{}:{}", file_, std::max<int>(1, static_cast<int>(src.begin.line)),
                     std::max<int>(1, static_cast<int>(src.begin.column)));
}

SourceRef TomlReader::ref(const toml::node* at, std::string key) const {
  SourceRef r;
  r.file = file_;
  r.key = std::move(key);
  if (!at) return r;
  const auto& src = at->source();
  if (src.path && src.path->starts_with(override_source_prefix)) {
    r.key += fmt::format(" (from {})", *src.path);
    return r;
  }
  r.line = std::max<int>(1, static_cast<int>(src.begin.line));
  r.column = std::max<int>(1, static_cast<int>(src.begin.column));
  return r;
}

void TomlReader::fail(const toml::node* at, std::string_view key, std::string_view what) const {
  throw InputError(fmt::format("{}: {}: {}", where(at), key.empty() ? "(deck)" : key, what));
}

void TomlReader::check_keys(const toml::table& table, const std::string& pattern, const std::string& path) const {
  for (const auto& [k, n] : table) {
    const std::string key(k.str());
    const std::string child = path.empty() ? key : path + "." + key;
    const KeyDescriptor* d = find_child_key(pattern, key);
    if (!d) {
      const std::string near = nearest_child_key(pattern, key);
      fail(&n, child, near.empty() ? "unknown key" : fmt::format("unknown key (did you mean '{}'?)", near));
    }
    if (d->type == KeyType::section) {
      if (!n.is_table()) fail(&n, child, fmt::format("expected a table, got {}", describe_type(n)));
      check_keys(*n.as_table(), std::string(d->path), child);
    } else if (d->type == KeyType::section_array) {
      if (!is_array_of_tables(n))
        fail(&n, child, fmt::format("expected an array of tables ([[{}]]), got {}", child, describe_type(n)));
      const auto& a = *n.as_array();
      for (std::size_t i = 0; i < a.size(); ++i)
        check_keys(*a[i].as_table(), std::string(d->path) + "[]", fmt::format("{}[{}]", child, i));
    }  // values are type-checked when read, with the message of their own type
  }
}

void TomlReader::refuse_keys(const toml::table& table, const std::string& pattern, const std::string& path,
                             KeyMethod refused, std::string_view why) const {
  for (const auto& [k, n] : table) {
    const std::string key(k.str());
    const std::string child = path.empty() ? key : path + "." + key;
    const KeyDescriptor* d = find_child_key(pattern, key);  // every key is declared (check_keys ran)
    if (key_method(d->path) == refused) fail(&n, child, why);
    if (d->type == KeyType::section) {
      refuse_keys(*n.as_table(), std::string(d->path), child, refused, why);
    } else if (d->type == KeyType::section_array) {
      const auto& a = *n.as_array();
      for (std::size_t i = 0; i < a.size(); ++i)
        refuse_keys(*a[i].as_table(), std::string(d->path) + "[]", fmt::format("{}[{}]", child, i), refused, why);
    }
  }
}

Section TomlReader::section(const Section& s, std::string_view key) const {
  Section out;
  out.path = s.child(key);
  out.pattern = std::string(descriptor(s, key).path);
  out.anchor = s.table ? static_cast<const toml::node*>(s.table) : s.anchor;
  if (const toml::node* n = node(s, key)) {
    out.table = n->as_table();
    out.anchor = n;
  }
  return out;
}

std::vector<Section> TomlReader::section_array(const Section& s, std::string_view key) const {
  std::vector<Section> out;
  const toml::node* n = node(s, key);
  if (!n) return out;
  const std::string pattern = std::string(descriptor(s, key).path) + "[]";
  const auto& a = *n->as_array();
  for (std::size_t i = 0; i < a.size(); ++i)
    out.push_back(Section{a[i].as_table(), &a[i], fmt::format("{}[{}]", s.child(key), i), pattern});
  return out;
}

const toml::node* TomlReader::node(const Section& s, std::string_view key) const {
  return s.table ? s.table->get(key) : nullptr;
}

const KeyDescriptor& TomlReader::descriptor(const Section& s, std::string_view key) const {
  const KeyDescriptor* d = find_child_key(s.pattern, key);
  if (!d) throw std::logic_error(fmt::format("deck schema has no key {}.{}", s.pattern, key));
  return *d;
}

void TomlReader::fail_missing(const Section& s, std::string_view key, std::string_view why) const {
  fail(s.table ? static_cast<const toml::node*>(s.table) : s.anchor, s.child(key),
       why.empty() ? std::string("missing required key") : fmt::format("missing required key ({})", why));
}

void TomlReader::refuse(const Section& s, std::string_view key, std::string_view why) const {
  if (const toml::node* n = node(s, key)) fail(n, s.child(key), why);
}

const toml::node* TomlReader::value_or_default(const Section& s, std::string_view key) const {
  if (const toml::node* n = node(s, key)) return n;
  const KeyDescriptor& d = descriptor(s, key);
  if (d.default_toml.empty()) return nullptr;
  defaults_.push_back(toml::parse(fmt::format("v = {}", d.default_toml), std::string_view("default")));
  return defaults_.back().get("v");
}

double TomlReader::as_real(const toml::node& n, const std::string& key, const KeyDescriptor& d) const {
  if (!is_number(n)) fail(&n, key, fmt::format("expected a number, got {}", describe_type(n)));
  const double v = number(n);
  if (!std::isfinite(v)) fail(&n, key, fmt::format("must be finite (got {})", v));
  if (!d.range.contains(v)) fail(&n, key, fmt::format("{} (got {})", must_be(d.range), v));
  if (d.unit == "°C" && v < absolute_zero)
    fail(&n, key, fmt::format("{} °C is below absolute zero ({} °C)", v, absolute_zero));
  return v;
}

std::vector<double> TomlReader::as_numbers(const toml::node& n, const std::string& key, const Range& range) const {
  const auto* a = n.as_array();
  if (!a) fail(&n, key, fmt::format("expected an array of numbers, got {}", describe_type(n)));
  std::vector<double> v;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    const std::string ki = fmt::format("{}[{}]", key, i);
    if (!is_number(e)) fail(&e, ki, fmt::format("expected a number, got {}", describe_type(e)));
    const double x = number(e);
    if (!std::isfinite(x)) fail(&e, ki, fmt::format("must be finite (got {})", x));
    if (!range.contains(x)) fail(&e, ki, fmt::format("{} (got {})", must_be(range), x));
    v.push_back(x);
  }
  return v;
}

Table1D TomlReader::as_table(const toml::node& n, const std::string& key, const KeyDescriptor& d) const {
  const std::string_view xname = d.type == KeyType::time_table ? "t" : "T";
  if (is_number(n)) return Table1D(as_real(n, key, d));
  const auto* t = n.as_table();
  if (!t)
    fail(&n, key, fmt::format("expected a number or a table {{ {} = [...], value = [...] }}, got {}", xname,
                              describe_type(n)));
  for (const auto& [k, e] : *t)
    if (k.str() != xname && k.str() != "value")
      fail(&e, fmt::format("{}.{}", key, k.str()), fmt::format("unknown key (expected {} and value)", xname));
  const toml::node* xn = t->get(xname);
  const toml::node* yn = t->get("value");
  if (!xn) fail(&n, fmt::format("{}.{}", key, xname), "missing required key");
  if (!yn) fail(&n, fmt::format("{}.value", key), "missing required key");
  const std::string xkey = fmt::format("{}.{}", key, xname);
  std::vector<double> x = as_numbers(*xn, xkey, Range{});
  std::vector<double> y = as_numbers(*yn, key + ".value", d.range);
  if (x.empty()) fail(xn, xkey, "needs at least one point");
  if (x.size() != y.size())
    fail(yn, key + ".value", fmt::format("has {} values for {} {} points", y.size(), x.size(), xname));
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      fail(&(*xn->as_array())[i], xkey,
           fmt::format("must be strictly increasing ({}[{}] = {} after {}[{}] = {})", xname, i, x[i], xname, i - 1,
                       x[i - 1]));
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (xname == "T" && x[i] < absolute_zero)
      fail(&(*xn->as_array())[i], fmt::format("{}[{}]", xkey, i),
           fmt::format("{} °C is below absolute zero ({} °C)", x[i], absolute_zero));
    if (d.unit == "°C" && y[i] < absolute_zero)
      fail(&(*yn->as_array())[i], fmt::format("{}.value[{}]", key, i),
           fmt::format("{} °C is below absolute zero ({} °C)", y[i], absolute_zero));
  }
  return Table1D(std::move(x), std::move(y));
}

double TomlReader::real(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  return as_real(*n, s.child(key), descriptor(s, key));
}

std::optional<double> TomlReader::optional_real(const Section& s, std::string_view key) const {
  const toml::node* n = node(s, key);
  if (!n) return std::nullopt;
  return as_real(*n, s.child(key), descriptor(s, key));
}

int TomlReader::integer(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const std::string k = s.child(key);
  if (!n->is_integer()) fail(n, k, fmt::format("expected an integer, got {}", describe_type(*n)));
  const auto v = *n->value<std::int64_t>();
  const KeyDescriptor& d = descriptor(s, key);
  if (!d.range.contains(static_cast<double>(v))) fail(n, k, fmt::format("{} (got {})", must_be(d.range), v));
  if (v > 2'000'000'000) fail(n, k, fmt::format("is too large (got {})", v));
  return static_cast<int>(v);
}

bool TomlReader::boolean(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  if (!n->is_boolean()) fail(n, s.child(key), fmt::format("expected true or false, got {}", describe_type(*n)));
  return *n->value<bool>();
}

std::string TomlReader::string(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  if (!n->is_string()) fail(n, s.child(key), fmt::format("expected a string, got {}", describe_type(*n)));
  std::string v = *n->value<std::string>();
  if (v.empty()) fail(n, s.child(key), "must not be empty");
  return v;
}

std::string TomlReader::choice(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const KeyDescriptor& d = descriptor(s, key);
  const std::string k = s.child(key);
  if (!n->is_string())
    fail(n, k, fmt::format("expected one of {}, got {}", choices_text(d.choices), describe_type(*n)));
  const std::string v = *n->value<std::string>();
  const auto c = split_choices(d.choices);
  if (std::find(c.begin(), c.end(), v) == c.end())
    fail(n, k, fmt::format("expected one of {}, got '{}'", choices_text(d.choices), v));
  return v;
}

std::vector<std::string> TomlReader::choice_list(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const KeyDescriptor& d = descriptor(s, key);
  const std::string k = s.child(key);
  const auto* a = n->as_array();
  if (!a) fail(n, k, fmt::format("expected an array of strings, got {}", describe_type(*n)));
  const auto c = split_choices(d.choices);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    const std::string ki = fmt::format("{}[{}]", k, i);
    if (!e.is_string()) fail(&e, ki, fmt::format("expected a string, got {}", describe_type(e)));
    const std::string v = *e.value<std::string>();
    if (std::find(c.begin(), c.end(), v) == c.end())
      fail(&e, ki, fmt::format("expected one of {}, got '{}'", choices_text(d.choices), v));
    if (std::find(out.begin(), out.end(), v) != out.end()) fail(&e, ki, fmt::format("'{}' is listed twice", v));
    out.push_back(v);
  }
  return out;
}

std::vector<double> TomlReader::real_list(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const std::string k = s.child(key);
  std::vector<double> v = as_numbers(*n, k, descriptor(s, key).range);
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      fail(&(*n->as_array())[i], fmt::format("{}[{}]", k, i),
           fmt::format("must be strictly increasing (got {} after {})", v[i], v[i - 1]));
  return v;
}

std::array<double, 3> TomlReader::point(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const std::string k = s.child(key);
  const std::vector<double> v = as_numbers(*n, k, descriptor(s, key).range);
  if (v.size() != 2 && v.size() != 3) fail(n, k, fmt::format("expected [x, y] or [x, y, z], got {} numbers", v.size()));
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

std::vector<std::array<double, 3>> TomlReader::point_list(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  const std::string k = s.child(key);
  const toml::array* a = n->as_array();
  if (!a || a->size() < 2) fail(n, k, "expected an array of at least two points [[x, y], [x, y], ...]");
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string ki = fmt::format("{}[{}]", k, i);
    const std::vector<double> v = as_numbers((*a)[i], ki, descriptor(s, key).range);
    if (v.size() != 2 && v.size() != 3)
      fail(&(*a)[i], ki, fmt::format("expected [x, y] or [x, y, z], got {} numbers", v.size()));
    out.push_back({v[0], v[1], v.size() == 3 ? v[2] : 0.0});
  }
  return out;
}

Table1D TomlReader::table(const Section& s, std::string_view key) const {
  const toml::node* n = value_or_default(s, key);
  if (!n) fail_missing(s, key);
  return as_table(*n, s.child(key), descriptor(s, key));
}

std::optional<Table1D> TomlReader::optional_table(const Section& s, std::string_view key) const {
  const toml::node* n = node(s, key);
  if (!n) return std::nullopt;
  return as_table(*n, s.child(key), descriptor(s, key));
}

}  // namespace meniscus::input_detail
