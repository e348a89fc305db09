// SPDX-License-Identifier: MIT
// Line probes: bilinear/trilinear interpolation reproduces a linear nodal field exactly, on square and on
// distorted cells (a linear field lies in the Q1 space, so this holds for any valid cell); cell fields take the
// value of the cell that contains the point; the CSV has the documented columns; outside points are named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"
#include "meniscus/mesh/mesh_checks.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

Mesh unit_mesh(const char* geo, int n) {
  MeshOptions opt;
  opt.parameters = {{"n", static_cast<double>(n)}};
  return read_mesh(fs::path(MENISCUS_SOURCE_DIR) / "meshes" / geo, opt);
}

/// Moves every interior node by a deterministic offset of up to 0.2 cell sizes (cells stay valid).
void distort(Mesh& m, double h) {
  for (int i = 0; i < m.num_nodes(); ++i) {
    bool interior = true;
    for (int d = 0; d < m.dim(); ++d) {
      const double x = m.coordinates[3 * i + d];
      interior = interior && x > 1e-12 && x < 1.0 - 1e-12;
    }
    if (!interior) continue;
    for (int d = 0; d < m.dim(); ++d) m.coordinates[3 * i + d] += 0.2 * h * std::sin(3.7 * i + 1.3 * d);
  }
  check_cells(m);
}

double linear(const double* x) { return 2.0 + 3.0 * x[0] - 5.0 * x[1] + 0.5 * x[2]; }

ProbeConfig probe(const char* name, std::array<double, 3> a, std::array<double, 3> b, int points) {
  ProbeConfig p;
  p.name = name;
  p.start = a;
  p.end = b;
  p.points = points;
  return p;
}

void expect_linear_exact(const Mesh& m, const std::vector<ProbeConfig>& configs) {
  std::vector<double> t, u;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const double* x = &m.coordinates[3 * i];
    t.push_back(linear(x));
    u.insert(u.end(), {x[0], 2 * x[1], x[0] + x[1] + x[2]});
  }
  const LineProbes probes(m, configs);
  for (int p = 0; p < static_cast<int>(configs.size()); ++p) {
    const auto ts = probes.sample(p, {"temperature", 1, t}, false);
    const auto us = probes.sample(p, {"displacement", 3, u}, false);
    const auto& pts = probes.probes()[p].points;
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(configs[p].points));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double* x = pts[i].x.data();
      EXPECT_NEAR(ts[i], linear(x), 1e-13) << configs[p].name << " point " << i;
      EXPECT_NEAR(us[3 * i + 0], x[0], 1e-13);
      EXPECT_NEAR(us[3 * i + 1], 2 * x[1], 1e-13);
      EXPECT_NEAR(us[3 * i + 2], x[0] + x[1] + x[2], 1e-13);
    }
  }
}

TEST(LineProbes, LinearFieldExactOnSquares) {
  const Mesh m = unit_mesh("unit_square.geo", 4);
  expect_linear_exact(m, {probe("diag", {0, 0, 0}, {1, 1, 0}, 11), probe("oblique", {0.05, 0.9, 0}, {0.97, 0.13, 0}, 7),
                          probe("edge", {0, 0.3, 0}, {1, 0.3, 0}, 2), probe("one", {0.5, 0.5, 0}, {0.5, 0.5, 0}, 1)});
}

TEST(LineProbes, LinearFieldExactOnDistortedQuadsAndHexes) {
  Mesh q = unit_mesh("unit_square.geo", 5);
  distort(q, 0.2);
  expect_linear_exact(q, {probe("a", {0.01, 0.02, 0}, {0.99, 0.97, 0}, 23), probe("b", {0.9, 0.05, 0}, {0.1, 0.8, 0}, 9)});
  Mesh h = unit_mesh("unit_cube.geo", 3);
  distort(h, 1.0 / 3);
  expect_linear_exact(h, {probe("a", {0.01, 0.02, 0.03}, {0.99, 0.97, 0.95}, 17),
                          probe("b", {0.9, 0.05, 0.5}, {0.1, 0.8, 0.2}, 8)});
}

TEST(LineProbes, CellFieldIsTheContainingCell) {
  const Mesh m = unit_mesh("unit_square.geo", 4);
  std::vector<double> centroid_x;  // cell field: the x of the cell centroid
  for (int c = 0; c < m.num_cells(); ++c) {
    double x = 0.0;
    for (int a = 0; a < 4; ++a) x += 0.25 * m.coordinates[3 * m.blocks[0].cells_to_nodes[4 * c + a]];
    centroid_x.push_back(x);
  }
  const LineProbes probes(m, {probe("row", {0.1, 0.6, 0}, {0.9, 0.6, 0}, 4)});
  const auto v = probes.sample(0, {"cx", 1, centroid_x}, true);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = probes.probes()[0].points[i].x[0];
    // centre of the column holding x (no point lies on a cell edge); gmsh places the nodes to ~1e-12
    EXPECT_NEAR(v[i], (std::floor(x / 0.25) + 0.5) * 0.25, 1e-9) << i;
  }
}

TEST(LineProbes, CsvColumnsAndValues) {
  const Mesh m = unit_mesh("unit_square.geo", 2);
  std::vector<double> t, stress(static_cast<std::size_t>(6 * m.num_cells()), 1.5);
  for (int i = 0; i < m.num_nodes(); ++i) t.push_back(linear(&m.coordinates[3 * i]));
  const LineProbes probes(m, {probe("line", {0, 0, 0}, {0.6, 0.8, 0}, 3)});
  // Serial write on every rank: one folder per process (rank and rank count), so test_io and test_io_np2 can
  // run at the same time (ctest -j) without clearing each other's files.
  const Communicator comm = Communicator::world();
  const auto dir = fs::path(MENISCUS_BINARY_DIR) / "test_output" / "io" /
                   ("probes_csv_np" + std::to_string(comm.size()) + "_r" + std::to_string(comm.rank()));
  fs::remove_all(dir);
  const FieldView nodes[] = {{"temperature", 1, t}};
  const FieldView cells[] = {{"stress", 6, stress}};
  probes.write(dir, 0, 0.0, nodes, cells);
  probes.write(dir, 1, 2.5, nodes, cells);
  std::ifstream in(dir / "probes" / "line_000001.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "distance_m,x,y,z,temperature,stress_xx,stress_yy,stress_zz,stress_yz,stress_xz,stress_xy");
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 11u);
    EXPECT_NEAR(v[0], 0.5 * rows, 1e-15);  // |(0.6, 0.8)| / 2 per point
    EXPECT_NEAR(v[4], linear(&v[1]), 1e-13);
    EXPECT_EQ(v[10], 1.5);
  }
  EXPECT_EQ(rows, 3);
  std::ifstream times(dir / "probes" / "times.csv");
  std::stringstream all;
  all << times.rdbuf();
  EXPECT_EQ(all.str(), "output_index,time_s\n0,0\n1,2.5\n");
}

TEST(LineProbes, OutsidePointNamesTheProbe) {
  const Mesh m = unit_mesh("unit_square.geo", 2);
  ProbeConfig p = probe("too_long", {0.5, 0.5, 0}, {1.5, 0.5, 0}, 3);
  p.where = {"deck.toml", 12, 3, "output.probe[0]"};
  try {
    LineProbes probes(m, {p});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'too_long'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("deck.toml:12:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("point 2"), std::string::npos) << msg;  // (1, 0.5) is on the boundary, (1.5, 0.5) is not
  }
  EXPECT_THROW(LineProbes(m, {probe("lifted", {0.5, 0.5, 0.1}, {0.6, 0.5, 0.1}, 2)}), InputError);
}

}  // namespace
}  // namespace meniscus
