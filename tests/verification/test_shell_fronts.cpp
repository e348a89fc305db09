// SPDX-License-Identifier: MIT
// Shell-front positions along a probe line (solver/shell_fronts.hpp). The interpolation first: a temperature linear
// between probe points puts the front exactly where the line crosses the isotherm. Then the Weiner–Boley slab
// (cases/weiner_boley_2d.toml, 0.1 mm cells, the probe from the chill face into the liquid) to 3 s: the solidus
// front of probes/thickness_fronts.csv against the analytical front s(t) = 2λ√(κt), within one cell (measured:
// 0.027, 0.033, 0.044, 0.045 mm off at 0.5, 1, 2, 3 s with 0.1 mm cells).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "meniscus/solver/shell_fronts.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/simulation.hpp"
#include "meniscus/verification/weiner_boley.hpp"

namespace fs = std::filesystem;
using namespace meniscus;

TEST(ShellFronts, LinearInterpolationBetweenProbePoints) {
  const std::vector<double> d{0.0, 1.0, 2.0, 3.0}, t{1000.0, 1200.0, 1400.0, 1600.0};
  const std::vector<double> iso(4, 1494.4);
  EXPECT_DOUBLE_EQ(front_position(d, t, iso), 2.0 + 94.4 / 200.0);
  EXPECT_EQ(front_position(d, t, std::vector<double>(4, 900.0)), 0.0);   // no shell: the line starts above it
  EXPECT_EQ(front_position(d, t, std::vector<double>(4, 1700.0)), 3.0);  // solid to the end of the line
  // The half-solid isotherm of a linear liquid fraction is the mean of solidus and liquidus.
  ThermalProperties m;
  m.solidus = 1411.79, m.liquidus = 1500.7;
  m.liquid_fraction = Table1D({1411.79, 1500.7}, {0.0, 1.0});
  EXPECT_NEAR(front_isotherms(m).half_solid, 0.5 * (1411.79 + 1500.7), 1e-9);
}

TEST(ShellFronts, WeinerBoleySolidusFrontWithinOneCellOfTheAnalyticalFront) {
  const Case c = load_case(std::string(MENISCUS_SOURCE_DIR) + "/cases/weiner_boley_2d.toml",
                           {"time.end=3", "output.times=[0.5, 1.0, 2.0, 3.0]"});
  const fs::path dir = fs::path(MENISCUS_BINARY_DIR) / "test_output" / "shell_fronts";
  fs::remove_all(dir);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  RunOptions opt;
  opt.output_dir = dir;
  opt.progress = false;
  sim.run(opt);
  const WeinerBoley ref{};
  const double h = 1e-4;  // cell size of the deck's mesh, m
  std::ifstream in(dir / "probes" / "thickness_fronts.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,solidus_m,half_solid_m,liquidus_m");
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 4u);
    ++rows;
    SCOPED_TRACE(v[0]);
    if (v[0] == 0.0) {  // the initial state: all liquid
      EXPECT_EQ(v[1], 0.0);
      continue;
    }
    EXPECT_NEAR(v[1], ref.front_position(v[0]), h) << "analytical " << ref.front_position(v[0]);
    std::printf("t %g front %.6g analytical %.6g\n", v[0], v[1], ref.front_position(v[0]));
    // The mushy range is 0.1 °C wide: the three fronts lie within two cells (the nodes either side of the mushy
    // one), in order.
    EXPECT_LE(v[1], v[2]);
    EXPECT_LE(v[2], v[3]);
    EXPECT_LT(v[3] - v[1], 2.0 * h);
  }
  EXPECT_EQ(rows, 5);
}
