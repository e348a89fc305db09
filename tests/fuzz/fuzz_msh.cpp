// SPDX-License-Identifier: MIT
// Fuzz harness: the gmsh .msh reader and the mesh checks. .msh text in; InputError, or a Mesh whose every index is
// in range, whose node sets are sorted and unique, and whose cells all have a positive Jacobian.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"
#include "meniscus/mesh/mesh_checks.hpp"

namespace {

using namespace meniscus;

void check_invariants(const Mesh& m) {
  const auto nodes = static_cast<std::int32_t>(m.num_nodes());
  const auto in_range = [&](std::int32_t n) { return n >= 0 && n < nodes; };
  if (m.coordinates.size() != 3 * static_cast<std::size_t>(nodes) || m.node_source_ids.size() != m.coordinates.size() / 3)
    fuzz::broken("coordinates and node ids disagree");
  if (m.blocks.empty()) fuzz::broken("a mesh without blocks");
  int first = 0;
  for (const CellBlock& b : m.blocks) {
    if (b.first_cell != first) fuzz::broken("blocks are not concatenated");
    if (b.cells_to_nodes.size() % nodes_per_cell(m.kind) != 0) fuzz::broken("a partial cell");
    if (!std::all_of(b.cells_to_nodes.begin(), b.cells_to_nodes.end(), in_range)) fuzz::broken("a cell node out of range");
    for (int c = 0; c < b.num_cells(m.kind); ++c)
      if (!(min_scaled_jacobian(m, b.cells_to_nodes.data() + c * nodes_per_cell(m.kind)) > 0.0))
        fuzz::broken("a cell with det J <= 0 passed the checks");
    first += b.num_cells(m.kind);
  }
  for (const FacetSet& s : m.facet_sets) {
    if (s.facets_to_nodes.size() != s.facets_to_cells.size() * nodes_per_facet(m.kind)) fuzz::broken("facet counts");
    if (!std::all_of(s.facets_to_nodes.begin(), s.facets_to_nodes.end(), in_range)) fuzz::broken("a facet node out of range");
    for (std::int32_t c : s.facets_to_cells)
      if (c < 0 || c >= m.num_cells()) fuzz::broken("a facet's cell out of range");
  }
  for (const NodeSet& s : m.node_sets) {
    if (!std::all_of(s.nodes.begin(), s.nodes.end(), in_range)) fuzz::broken("a node-set node out of range");
    if (!std::is_sorted(s.nodes.begin(), s.nodes.end()) ||
        std::adjacent_find(s.nodes.begin(), s.nodes.end()) != s.nodes.end())
      fuzz::broken("a node set not sorted and unique");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::init_mpi();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fuzz::scratch_file("mesh.msh");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  Mesh mesh;
  try {
    mesh = read_mesh(file);
  } catch (const InputError&) {
    return 0;
  }
  check_invariants(mesh);
  return 0;
}
