// SPDX-License-Identifier: MIT
// docs/deck.md is generated from the schema: its generated part must equal deck_reference_markdown(), and every
// declared key must appear in it. Regenerate with: build/tests/input/update_deck_docs docs/deck.md
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "meniscus/input/deck_schema.hpp"

using namespace meniscus;

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(DeckDocs, GeneratedReferenceIsInStepWithTheSchema) {
  const std::string doc = read(std::filesystem::path(MENISCUS_SOURCE_DIR) / "docs/deck.md");
  const auto begin = doc.find(deck_reference_begin), end = doc.find(deck_reference_end);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::size_t from = begin + deck_reference_begin.size();
  const std::string generated = doc.substr(from, end - from);
  std::string expected(1, '\n');
  expected += deck_reference_markdown();
  expected += '\n';
  EXPECT_EQ(generated, expected)
      << "docs/deck.md is stale: run update_deck_docs docs/deck.md";
  for (const auto& k : deck_schema()) {
    const bool section = k.type == KeyType::section || k.type == KeyType::section_array;
    EXPECT_NE(doc.find(section ? std::string(k.path) : fmt::format("`{}`", k.path)), std::string::npos) << k.path;
  }
}

TEST(DeckDocs, SchemaIsWellFormed) {
  for (const auto& k : deck_schema()) {
    SCOPED_TRACE(std::string(k.path));
    EXPECT_FALSE(k.doc.empty());
    // Every key's parent section is declared, and is a section.
    const auto dot = k.path.rfind('.');
    if (dot != std::string_view::npos) {
      std::string_view parent = k.path.substr(0, dot);
      if (parent.ends_with("[]")) parent.remove_suffix(2);
      const KeyDescriptor* p = find_key(parent);
      ASSERT_NE(p, nullptr);
      EXPECT_TRUE(p->type == KeyType::section || p->type == KeyType::section_array);
    }
    // Required keys have no default; choice keys list their choices and a default among them.
    if (k.need == Need::required) {
      EXPECT_TRUE(k.default_toml.empty());
    }
    if (k.type == KeyType::choice || k.type == KeyType::choice_list) {
      EXPECT_FALSE(k.choices.empty());
    }
    if (k.type == KeyType::choice && !k.default_toml.empty()) {
      const std::string_view d = k.default_toml.substr(1, k.default_toml.size() - 2);
      EXPECT_NE(fmt::format("|{}|", k.choices).find(fmt::format("|{}|", d)), std::string::npos);
    }
  }
  EXPECT_EQ(nearest_child_key("time", "ned"), "end");
  EXPECT_EQ(nearest_child_key("", "outputs"), "output");
  EXPECT_EQ(nearest_child_key("time", "completely_different"), "");
}
