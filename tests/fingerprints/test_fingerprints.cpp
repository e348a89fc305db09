// SPDX-License-Identifier: MIT
// Each shipped case, cut short, against its gold fingerprint (fingerprint.hpp): the step count exactly, every
// energy and field norm to a relative 1e-9 (round-off of another compiler or instruction set; the build that
// wrote the gold file reproduces it bit for bit). A new deck in cases/ must get a fingerprint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fingerprint.hpp"

namespace meniscus::fingerprint {
namespace {

const std::filesystem::path source = MENISCUS_SOURCE_DIR;

std::string read(const std::filesystem::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

TEST(Fingerprints, EveryShippedCaseHasOne) {
  std::set<std::string> listed;
  for (const ShortRun& r : shipped_cases()) listed.insert(r.deck.filename().string());
  for (const auto& e : std::filesystem::directory_iterator(source / "cases"))
    if (e.path().extension() == ".toml") {
      EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path();
    }
}

class Fingerprint : public ::testing::TestWithParam<ShortRun> {};

TEST_P(Fingerprint, MatchesItsGoldFile) {
  const ShortRun& run = GetParam();
  const std::filesystem::path gold_file = source / "tests/fingerprints/gold" / (run.name + ".csv");
  ASSERT_TRUE(std::filesystem::exists(gold_file)) << gold_file << ": run update_fingerprints";
  const std::vector<Row> gold = from_csv(read(gold_file));
  const std::vector<Row> now = fingerprint(run, source);
  ASSERT_EQ(now.size(), gold.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    ASSERT_EQ(now[i].names, gold[i].names);
    for (std::size_t k = 0; k < now[i].values.size(); ++k) {
      const std::string& name = now[i].names[k];
      const double a = now[i].values[k], b = gold[i].values[k];
      if (name == "steps") {
        EXPECT_EQ(a, b) << run.name << " at output " << i;
      } else {
        EXPECT_NEAR(a, b, 1e-9 * std::max(std::abs(b), 1e-300)) << run.name << " " << name << " at output " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedCases, Fingerprint, ::testing::ValuesIn(shipped_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace meniscus::fingerprint
