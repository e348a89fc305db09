// SPDX-License-Identifier: MIT
// The overlapped halo exchange (Halo::begin/finish) and the boundary/interior split of the cells
// (boundary_cells.hpp) on a METIS-partitioned box: boundary cells are exactly those touching a shared node and
// the two subsets tile every block once; reordering puts them first as one run while every cell keeps its
// global id, connectivity and facets; a nodal field assembled as boundary cells → begin → interior cells →
// finish equals the serial assembly over the whole mesh at every node, and every copy of a shared node holds
// the same bits on every rank. ctest runs it on 3 ranks (and on 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "meniscus/core/structured_mesh.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/boundary_cells.hpp"

namespace meniscus {
namespace {

/// Contribution of global cell `cell` to component `c` of its local node slot `a`: irrational-ish, so the order
/// of a sum shows in its bits.
double contribution(std::int64_t cell, int a, int c) { return std::sin(1.0 + 0.37 * cell + 0.11 * a + 0.7 * c); }

struct Split {
  Mesh global, local;
  Distribution dist;
  Model model;  ///< only its blocks' connectivity and the split
};

Split make_split(int dim, int n, bool reorder) {
  Split s;
  BoxSpec spec;
  spec.dim = dim;
  spec.cells = {n, n + 3, dim == 3 ? n - 1 : 1};
  s.global = make_box_mesh(spec);
  s.local = distribute_mesh(s.global, Communicator::world(), s.dist);
  if (reorder) s.local = order_boundary_cells_first(std::move(s.local), s.dist);
  s.model.num_nodes = s.local.num_nodes();
  for (const CellBlock& cb : s.local.blocks) {
    Block b;
    b.name = cb.name;
    b.cells_to_nodes = cb.cells_to_nodes;
    b.geometry.nodes = nodes_per_cell(s.local.kind);
    b.geometry.cells = cb.num_cells(s.local.kind);
    s.model.blocks.push_back(std::move(b));
  }
  split_boundary_cells(s.model, s.dist.halo.shared_nodes());
  return s;
}

/// Adds the contributions of the cells of `subset` into field (3 per node) in cell order.
void assemble(const Split& s, CellSubset subset, std::vector<double>& field) {
  std::int64_t first = 0;
  for (const Block& b : s.model.blocks) {
    const CellRange whole{0, b.num_cells()};
    const int n = b.geometry.nodes;
    for (const CellRange& r : cells_of(b, subset, whole))
      for (int c = r.begin; c < r.end; ++c)
        for (int a = 0; a < n; ++a)
          for (int d = 0; d < 3; ++d)
            field[static_cast<std::size_t>(b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]) * 3 + d] +=
                contribution(s.dist.cell_global[first + c], a, d);
    first += b.num_cells();
  }
}

TEST(BoundaryCells, SubsetsTileTheCellsAndBoundaryCellsAreThoseOnSharedNodes) {
  for (int dim : {2, 3}) {
    for (const bool reorder : {false, true}) {
      const Split s = make_split(dim, dim == 2 ? 17 : 6, reorder);
      std::vector<std::uint8_t> shared(s.model.num_nodes, 0);
      for (std::int32_t i : s.dist.halo.shared_nodes()) shared[i] = 1;
      if (s.dist.size > 1) {
        EXPECT_FALSE(s.dist.halo.shared_nodes().empty());
      }
      for (const Block& b : s.model.blocks) {
        std::vector<int> seen(b.num_cells(), 0);
        for (const std::vector<CellRange>* runs : {&b.boundary_cells, &b.interior_cells}) {
          int last_end = -1;
          for (const CellRange& r : *runs) {
            EXPECT_LT(r.begin, r.end);
            EXPECT_GT(r.begin, last_end) << "runs are in cell order and never adjacent (merged)";
            last_end = r.end;
            for (int c = r.begin; c < r.end; ++c) {
              ++seen[c];
              bool touches = false;
              for (int a = 0; a < b.geometry.nodes; ++a)
                touches = touches || shared[b.cells_to_nodes[static_cast<std::size_t>(c) * b.geometry.nodes + a]];
              EXPECT_EQ(touches, runs == &b.boundary_cells) << "cell " << c << " in dim " << dim;
            }
          }
        }
        for (int c = 0; c < b.num_cells(); ++c) EXPECT_EQ(seen[c], 1) << "cell " << c;
        if (reorder) {  // one leading run of boundary cells, one run of interior cells
          EXPECT_LE(b.boundary_cells.size(), 1u);
          EXPECT_LE(b.interior_cells.size(), 1u);
          if (!b.boundary_cells.empty()) {
            EXPECT_EQ(b.boundary_cells.front().begin, 0);
          }
        }
      }
    }
  }
}

TEST(BoundaryCells, ReorderingKeepsEveryCellItsGlobalIdNodesAndFacets) {
  for (int dim : {2, 3}) {
    const Split plain = make_split(dim, dim == 2 ? 17 : 6, false);
    const Split s = make_split(dim, dim == 2 ? 17 : 6, true);
    ASSERT_EQ(s.dist.cell_global.size(), plain.dist.cell_global.size());
    std::vector<std::int64_t> a = plain.dist.cell_global, b = s.dist.cell_global;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "the same cells, permuted";
    const int n = nodes_per_cell(s.global.kind);
    const std::vector<std::int32_t>& global_conn = s.global.blocks.front().cells_to_nodes;  // one block "body"
    ASSERT_EQ(s.global.blocks.size(), 1u);
    const std::vector<std::int32_t>& conn = s.local.blocks.front().cells_to_nodes;
    for (std::size_t k = 0; k < s.dist.cell_global.size(); ++k)
      for (int v = 0; v < n; ++v)
        EXPECT_EQ(s.dist.node_global[conn[k * n + v]], global_conn[s.dist.cell_global[k] * n + v]) << "cell " << k;
    // Each facet still bounds its cell: the facet's nodes are nodes of that cell.
    const int nf = nodes_per_facet(s.local.kind);
    for (const FacetSet& fs : s.local.facet_sets)
      for (std::size_t f = 0; f < fs.facets_to_cells.size(); ++f)
        for (int v = 0; v < nf; ++v) {
          const std::int32_t node = fs.facets_to_nodes[f * nf + v];
          const std::int32_t* cell = &conn[static_cast<std::size_t>(fs.facets_to_cells[f]) * n];
          EXPECT_NE(std::find(cell, cell + n, node), cell + n) << fs.name << " facet " << f;
        }
  }
}

TEST(HaloOverlap, SplitAssemblyEqualsSerialAndCopiesAgreeBitForBit) {
  for (int dim : {2, 3}) {
    for (const bool reorder : {false, true}) {
      Split s = make_split(dim, dim == 2 ? 17 : 6, reorder);
      // Overlapped: the interior cells add while the exchange is in flight.
      std::vector<double> f(static_cast<std::size_t>(s.model.num_nodes) * 3, 0.0);
      assemble(s, CellSubset::boundary, f);
      s.dist.halo.begin(f, 3);
      assemble(s, CellSubset::interior, f);
      s.dist.halo.finish(f, 3);
      // Serial expectation over the whole global mesh.
      std::vector<double> expected(static_cast<std::size_t>(s.global.num_nodes()) * 3, 0.0);
      {
        std::int64_t cell = 0;
        const int n = nodes_per_cell(s.global.kind);
        for (const CellBlock& b : s.global.blocks)
          for (int c = 0; c < b.num_cells(s.global.kind); ++c, ++cell)
            for (int a = 0; a < n; ++a)
              for (int d = 0; d < 3; ++d)
                expected[static_cast<std::size_t>(b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]) * 3 + d] +=
                    contribution(cell, a, d);
      }
      for (int i = 0; i < s.model.num_nodes; ++i)
        for (int d = 0; d < 3; ++d)
          EXPECT_NEAR(f[i * 3 + d], expected[s.dist.node_global[i] * 3 + d], 1e-13) << "node " << s.dist.node_global[i];
      // The one-call sum of the same partials gives the same bits, for 1 and 3 components.
      std::vector<double> g(f.size(), 0.0);
      assemble(s, CellSubset::all, g);
      std::vector<double> g1(static_cast<std::size_t>(s.model.num_nodes));
      for (int i = 0; i < s.model.num_nodes; ++i) g1[i] = g[i * 3 + 1];
      s.dist.halo.sum(g, 3);
      s.dist.halo.sum(g1, 1);
      for (std::int32_t i : s.dist.halo.shared_nodes()) {
        for (int d = 0; d < 3; ++d) EXPECT_EQ(g[i * 3 + d], f[i * 3 + d]) << "shared node " << s.dist.node_global[i];
        EXPECT_EQ(g1[i], f[i * 3 + 1]);
      }
      // Every rank's copy of every node, gathered in global numbering, has the owner's bits. Rows carry a 4th
      // entry, 1, so the nodes a rank does not hold read as absent.
      const auto gather = [&](bool mine, bool owned_only) {
        std::vector<double> rows;
        std::vector<std::int64_t> ids;
        if (mine)
          for (int i = 0; i < s.model.num_nodes; ++i) {
            if (owned_only && !s.dist.node_owned[i]) continue;
            for (int d = 0; d < 3; ++d) rows.push_back(f[static_cast<std::size_t>(i) * 3 + d]);
            rows.push_back(1.0);
            ids.push_back(s.dist.node_global[i]);
          }
        const std::vector<char> bytes = gather_rows(Communicator::world(), {reinterpret_cast<const char*>(rows.data()),
                                                    rows.size() * sizeof(double)}, 4 * sizeof(double), ids,
                                                    s.global.num_nodes());
        std::vector<double> out(bytes.size() / sizeof(double));
        std::memcpy(out.data(), bytes.data(), bytes.size());
        return out;
      };
      const std::vector<double> owners = gather(true, true);
      for (int r = 0; r < s.dist.size; ++r) {
        const std::vector<double> copies = gather(s.dist.rank == r, false);
        if (s.dist.rank != 0) continue;
        std::int64_t compared = 0;
        for (std::int64_t node = 0; node < s.global.num_nodes(); ++node) {
          if (copies[node * 4 + 3] != 1.0) continue;  // not on rank r
          ++compared;
          for (int d = 0; d < 3; ++d)
            EXPECT_EQ(std::memcmp(&copies[node * 4 + d], &owners[node * 4 + d], sizeof(double)), 0)
                << "node " << node << " on rank " << r;
        }
        EXPECT_GT(compared, 0);
      }
    }
  }
}

TEST(HaloOverlap, OneExchangeAtATime) {
  // The pairing rules hold on any rank count (on one rank the exchange itself is empty).
  Split s = make_split(2, 9, true);
  std::vector<double> f(static_cast<std::size_t>(s.model.num_nodes) * 3, 1.0);
  s.dist.halo.begin(f, 3);
  EXPECT_THROW(s.dist.halo.begin(f, 3), std::logic_error);
  EXPECT_THROW(s.dist.halo.finish(f, 1), std::logic_error);
  s.dist.halo.finish(f, 3);
  EXPECT_THROW(s.dist.halo.finish(f, 3), std::logic_error) << "finish without begin";
  EXPECT_THROW(s.dist.halo.begin(f, 4), std::logic_error);
}

}  // namespace
}  // namespace meniscus
