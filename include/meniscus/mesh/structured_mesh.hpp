// SPDX-License-Identifier: MIT
// Structured quad4/hex8 box meshes built in memory: for tests, benchmarks and scaling studies where going
// through gmsh would only add set-up time. Groups follow the .geo meshes in meshes/: cells "body", facet sets
// (and node sets) "xmin" "xmax" "ymin" "ymax" ["zmin" "zmax"], and a node set "origin" (the node at x0).
#pragma once
#include <array>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct BoxSpec {
  std::array<int, 3> cells{1, 1, 1};        ///< cells per direction (nz ignored in 2D)
  std::array<double, 3> length{1, 1, 1};    ///< m
  std::array<double, 3> origin{0, 0, 0};    ///< m
  int dim = 2;
};

Mesh make_box_mesh(const BoxSpec& spec);

}  // namespace meniscus
