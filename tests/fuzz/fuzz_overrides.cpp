// SPDX-License-Identifier: MIT
// Fuzz harness: the `--set key=value` override parser. Each line of the input is one override, applied to a good
// deck (tests/input/good/weiner_boley.toml, with arrays of tables, named tables and inline tables to aim at);
// InputError, or a Deck whose echo parses back to the same echo.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  meniscus::fuzz::init_mpi();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace meniscus;
  static const std::filesystem::path file = fuzz::source_dir() / "tests/input/good/weiner_boley.toml";
  std::vector<std::string> overrides;
  std::string line;
  for (std::size_t i = 0; i < size && overrides.size() < 16; ++i) {
    if (data[i] == '\n') {
      overrides.push_back(line), line.clear();
    } else {
      line += static_cast<char>(data[i]);
    }
  }
  if (!line.empty()) overrides.push_back(line);
  Deck deck;
  try {
    deck = parse_deck(file, overrides);
  } catch (const InputError&) {
    return 0;
  }
  const std::string echo = describe_deck(deck);
  std::string again;
  try {
    again = describe_deck(parse_deck_text(echo, file));
  } catch (const InputError& e) {
    fuzz::broken(std::string("the echo of a valid deck does not parse: ") + e.what());
  }
  if (again != echo) fuzz::broken("echo → parse → echo changed the deck at " + fuzz::first_difference(echo, again));
  return 0;
}
