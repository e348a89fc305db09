// SPDX-License-Identifier: MIT
#include "meniscus/input/deck_diff.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>

namespace meniscus {
namespace {

/// Keys (and key prefixes, ending in '.') a restart may change; see deck_diff.hpp.
constexpr std::array<std::string_view, 7> run_control = {"time.end", "time.checkpoint_every", "time.progress_interval",
                                                         "time.energy_ratio_warning", "output.", "parallel.", "mesh."};

bool may_change(const std::string& key) {
  for (std::string_view k : run_control)
    if (k.ends_with('.') ? key.starts_with(k) : key == k) return true;
  return false;
}

/// A value as the deck echo writes it: numbers in shortest round-trip form, strings quoted, arrays in brackets.
std::string text_of(const toml::node& n) {
  if (const auto* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + text_of((*a)[i]);
    return s + "]";
  }
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = n.as_floating_point()) return fmt::format("{}", v->get());
  if (const auto* v = n.as_integer()) return fmt::format("{}", v->get());
  if (const auto* v = n.as_string()) return fmt::format("\"{}\"", v->get());
  std::ostringstream s;
  n.visit([&](const auto& x) { s << x; });
  return s.str();
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out);

void flatten_node(const toml::node& n, const std::string& key, std::map<std::string, std::string>& out) {
  if (const auto* t = n.as_table()) return flatten(*t, key + ".", out);
  if (const auto* a = n.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) flatten(*(*a)[i].as_table(), fmt::format("{}[{}].", key, i), out);
    out[key + ".count"] = std::to_string(a->size());
    return;
  }
  out[key] = text_of(n);
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, n] : t) flatten_node(n, prefix + std::string(k.str()), out);
}

}  // namespace

std::vector<std::string> restart_deck_differences(std::string_view then_echo, std::string_view now_echo) {
  std::map<std::string, std::string> a, b;
  try {
    flatten(toml::parse(then_echo, std::string_view("checkpoint")), "", a);
    flatten(toml::parse(now_echo, std::string_view("deck")), "", b);
  } catch (const toml::parse_error& e) {
    return {fmt::format("the recorded deck is not readable TOML ({})", e.description())};
  }
  std::vector<std::string> out;
  auto report = [&](const std::string& key, const std::string* x, const std::string* y) {
    if (may_change(key)) return;
    if (x && y && *x == *y) return;
    out.push_back(fmt::format("{}: {} → {}", key, x ? *x : "(absent)", y ? *y : "(absent)"));
  };
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    report(k, &v, it == b.end() ? nullptr : &it->second);
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) report(k, nullptr, &v);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace meniscus
