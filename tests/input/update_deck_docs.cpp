// SPDX-License-Identifier: MIT
// Rewrites the generated part of docs/deck.md from the schema:  update_deck_docs path/to/docs/deck.md
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "meniscus/input/deck_schema.hpp"

int main(int argc, char** argv) {
  using namespace meniscus;
  if (argc != 2) {
    std::fprintf(stderr, "usage: update_deck_docs docs/deck.md\n");
    return 2;
  }
  std::stringstream s;
  s << std::ifstream(argv[1]).rdbuf();
  std::string doc = s.str();
  const auto begin = doc.find(deck_reference_begin), end = doc.find(deck_reference_end);
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    std::fprintf(stderr, "update_deck_docs: %s lacks the generated-section markers\n", argv[1]);
    return 2;
  }
  const std::size_t from = begin + deck_reference_begin.size();
  std::string generated(1, '\n');
  generated += deck_reference_markdown();
  generated += '\n';
  doc.replace(from, end - from, generated);
  std::ofstream(argv[1]) << doc;
  return 0;
}
