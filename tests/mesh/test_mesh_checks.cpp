// SPDX-License-Identifier: MIT
// check_cells on hand-built cells: the exact det J of a square/cube, rejection of mirrored (inverted) and
// collapsed (degenerate) cells with the block and gmsh tag in the message, and facet outward orientation of
// a skewed hex (normal points from the cell centroid to the facet centroid).
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/facets.hpp"
#include "meniscus/mesh/mesh_checks.hpp"

namespace meniscus {
namespace {

Mesh one_hex(std::vector<double> coords, std::vector<std::int32_t> conn) {
  Mesh m;
  m.kind = CellKind::hex8;
  m.coordinates = std::move(coords);
  m.blocks.push_back({"shell", 0, std::move(conn), {42}});
  return m;
}

// A skewed, tapered hex: bottom unit square, top shifted by (0.3, 0.2) and scaled by 0.7, height 1.5.
std::vector<double> skewed_hex() {
  return {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.3, 0.2, 1.5, 1.0, 0.2, 1.5, 1.0, 0.9, 1.5, 0.3, 0.9, 1.5};
}

std::string error_of(const Mesh& m) {
  try {
    check_cells(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshChecks, ScaledJacobianOfSquareAndCube) {
  Mesh q;
  q.kind = CellKind::quad4;
  q.coordinates = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};
  q.blocks.push_back({"b", 0, {0, 1, 2, 3}, {7}});
  EXPECT_DOUBLE_EQ(min_scaled_jacobian(q, q.blocks[0].cells_to_nodes.data()), 0.25);  // (ℓ/2)² / ℓ²
  const Mesh c = one_hex({0, 0, 0, 3, 0, 0, 3, 3, 0, 0, 3, 0, 0, 0, 3, 3, 0, 3, 3, 3, 3, 0, 3, 3},
                         {0, 1, 2, 3, 4, 5, 6, 7});
  EXPECT_DOUBLE_EQ(min_scaled_jacobian(c, c.blocks[0].cells_to_nodes.data()), 0.125);
  EXPECT_NO_THROW(check_cells(c));
  EXPECT_NO_THROW(check_cells(one_hex(skewed_hex(), {0, 1, 2, 3, 4, 5, 6, 7})));
}

TEST(MeshChecks, MirroredHexIsInverted) {
  const std::string e = error_of(one_hex(skewed_hex(), {4, 5, 6, 7, 0, 1, 2, 3}));  // top and bottom swapped
  EXPECT_NE(e.find("inverted"), std::string::npos) << e;
  EXPECT_NE(e.find("'shell'"), std::string::npos) << e;
  EXPECT_NE(e.find("gmsh element 42"), std::string::npos) << e;
}

TEST(MeshChecks, CollapsedHexIsDegenerate) {
  auto x = skewed_hex();
  for (int d = 0; d < 3; ++d) x[3 * 6 + d] = x[3 * 5 + d];  // node 6 onto node 5: the corner det J vanishes
  const std::string e = error_of(one_hex(x, {0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_NE(e.find("degenerate"), std::string::npos) << e;
}

TEST(MeshChecks, HexFacetsPointOutward) {
  const Mesh m = one_hex(skewed_hex(), {0, 1, 2, 3, 4, 5, 6, 7});
  const FacetIndex index(m);
  std::array<double, 3> cell_c{};
  for (int a = 0; a < 8; ++a)
    for (int d = 0; d < 3; ++d) cell_c[d] += m.coordinates[3 * a + d] / 8;
  std::array<double, 3> total{};
  for (int f = 0; f < 6; ++f) {
    const auto n = index.facet_nodes({0, f});
    EXPECT_EQ(index.count(std::span(n.data(), 4)), 1);
    auto p = [&](int i, int d) { return m.coordinates[3 * n[i] + d]; };
    const std::array<double, 3> d1{p(2, 0) - p(0, 0), p(2, 1) - p(0, 1), p(2, 2) - p(0, 2)};
    const std::array<double, 3> d2{p(3, 0) - p(1, 0), p(3, 1) - p(1, 1), p(3, 2) - p(1, 2)};
    const std::array<double, 3> a{0.5 * (d1[1] * d2[2] - d1[2] * d2[1]), 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]),
                                  0.5 * (d1[0] * d2[1] - d1[1] * d2[0])};
    double out = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double fc = 0.25 * (p(0, d) + p(1, d) + p(2, d) + p(3, d));
      out += a[d] * (fc - cell_c[d]);
      total[d] += a[d];
    }
    EXPECT_GT(out, 0.0) << "facet " << f;
  }
  for (double t : total) EXPECT_NEAR(t, 0.0, 1e-14);  // a closed surface has zero total area vector
}

}  // namespace
}  // namespace meniscus
