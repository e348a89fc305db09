// SPDX-License-Identifier: MIT
// mesh_fingerprint: the same mesh read twice gives the same value; one coordinate moved by one ulp, one node of
// one cell swapped, one group renamed or one node dropped from a node set each give another.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "meniscus/mesh/gmsh_reader.hpp"
#include "meniscus/mesh/mesh_fingerprint.hpp"

namespace {

using namespace meniscus;

Mesh square() {
  MeshOptions o;
  o.parameters = {{"n", 3.0}};
  return read_mesh(std::filesystem::path(MENISCUS_SOURCE_DIR) / "meshes/unit_square.geo", o);
}

TEST(MeshFingerprint, SameMeshSameValue) { EXPECT_EQ(mesh_fingerprint(square()), mesh_fingerprint(square())); }

TEST(MeshFingerprint, EveryPartCounts) {
  const Mesh m = square();
  const std::uint64_t f = mesh_fingerprint(m);
  Mesh a = m;
  a.coordinates[7] = std::nextafter(a.coordinates[7], 1e9);
  EXPECT_NE(mesh_fingerprint(a), f);
  Mesh b = m;
  std::swap(b.blocks[0].cells_to_nodes[0], b.blocks[0].cells_to_nodes[1]);
  EXPECT_NE(mesh_fingerprint(b), f);
  Mesh c = m;
  c.facet_sets[0].name += "x";
  EXPECT_NE(mesh_fingerprint(c), f);
  Mesh d = m;
  d.node_sets.back().nodes.pop_back();
  EXPECT_NE(mesh_fingerprint(d), f);
}

}  // namespace
