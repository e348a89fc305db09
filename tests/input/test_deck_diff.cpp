// SPDX-License-Identifier: MIT
// restart_deck_differences on real deck echoes: the same deck gives nothing, a changed physics key names itself
// with both values, run-control keys (time.end, output, parallel, mesh) are allowed to change, and an added
// boundary condition shows as keys present on one side only.
#include <gtest/gtest.h>

#include <filesystem>

#include "meniscus/input/deck_diff.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

namespace {

std::string echo(const std::vector<std::string>& overrides = {}) {
  return describe_deck(parse_deck(fs::path(MENISCUS_SOURCE_DIR) / "tests/input/good/weiner_boley.toml", overrides));
}

TEST(DeckDiff, SameDeckHasNoDifferences) { EXPECT_TRUE(restart_deck_differences(echo(), echo()).empty()); }

TEST(DeckDiff, PhysicsKeyIsNamedWithBothValues) {
  const auto d = restart_deck_differences(echo(), echo({"material.table1.poisson_ratio=0.25", "time.target_dt=2e-4"}));
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "material.table1.poisson_ratio: 0.3 → 0.25");
  EXPECT_EQ(d[1], "time.target_dt: 0.0001 → 0.0002");
}

TEST(DeckDiff, RunControlMayChange) {
  EXPECT_TRUE(restart_deck_differences(echo(), echo({"time.end=30", "output.interval=2", "time.progress_interval=5",
                                                     "time.checkpoint_every=1", "parallel.solid_cell_weight=3",
                                                     "mesh.scale=2"}))
                  .empty());
}

TEST(DeckDiff, KeysOnOneSideOnly) {
  const std::string a = "[time]\nend = 1.0\n", b = "[time]\nend = 2.0\ntarget_dt = 1e-4\n[[thermal_bc]]\ngroup = \"x\"\n";
  const auto d = restart_deck_differences(a, b);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "thermal_bc.count: (absent) → 1");
  EXPECT_EQ(d[1], "thermal_bc[0].group: (absent) → \"x\"");
  EXPECT_EQ(d[2], "time.target_dt: (absent) → 0.0001");
}

TEST(DeckDiff, DamagedEchoIsReportedNotThrown) {
  const auto d = restart_deck_differences("[time\nend = ", echo());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("not readable TOML"), std::string::npos);
}

}  // namespace
