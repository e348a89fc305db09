// SPDX-License-Identifier: MIT
// The nodal sums across ranks (NodalSum, in global cell order) and the boundary/interior split of the cells
// (boundary_cells.hpp) on a METIS-partitioned box: boundary cells are exactly those touching a shared node and
// the two subsets tile every block once; reordering puts them first as one run while every cell keeps its
// global id, connectivity and facets; a nodal field summed as boundary corners → begin → interior corners →
// finish has, at every node and on every rank that holds it, the bits of the serial sum over the whole mesh
// (own terms, then the cells in global order), whatever the partition and the local cell order. ctest runs it
// on 3 ranks (and on 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/parallel/nodal_sum.hpp"
#include "meniscus/model/model.hpp"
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
  std::vector<std::int32_t> corner_nodes;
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
  s.model.num_cells = s.local.num_cells();
  s.model.dim = dim;
  std::vector<std::int32_t>& corner_nodes = s.corner_nodes;
  for (const CellBlock& cb : s.local.blocks) {
    Block b;
    b.name = cb.name;
    b.first_cell = cb.first_cell;
    b.cells_to_nodes = cb.cells_to_nodes;
    b.geometry.nodes = nodes_per_cell(s.local.kind);
    b.geometry.cells = cb.num_cells(s.local.kind);
    corner_nodes.insert(corner_nodes.end(), cb.cells_to_nodes.begin(), cb.cells_to_nodes.end());
    s.model.blocks.push_back(std::move(b));
  }
  split_boundary_cells(s.model, s.dist.shared_nodes);
  s.model.node_corners = make_corner_gather(corner_nodes, s.model.num_nodes, nodes_per_cell(s.local.kind),
                                            s.dist.cell_global);
  return s;
}

NodalSum make_sum(const Split& s) {
  return NodalSum(Communicator::world(), s.model.node_corners, s.corner_nodes, s.dist.cell_global,
                  s.dist.node_global, s.dist.node_owned, s.dist.shared_nodes, s.dist.shared_ranks);
}

/// The node's own term (loads, contact), put in by its owner.
double own_term(std::int64_t node, int c) { return std::cos(0.3 + 0.53 * node + 0.9 * c); }

/// Writes the corner values of the cells of `subset` (comps per corner) as the kernels do: into `corner` at the
/// nodes flagged in `gathered` (no flags: every node), else added straight into `nodal` (stride 3).
void write_corners(const Split& s, CellSubset subset, int comps, std::vector<double>& corner,
                   const std::vector<std::uint8_t>& gathered = {}, std::vector<double>* nodal = nullptr) {
  for (const Block& b : s.model.blocks) {
    const CellRange whole{0, b.num_cells()};
    const int n = b.geometry.nodes;
    for (const CellRange& r : cells_of(b, subset, whole))
      for (int c = r.begin; c < r.end; ++c)
        for (int a = 0; a < n; ++a) {
          const std::int32_t node = b.cells_to_nodes[static_cast<std::size_t>(c) * n + a];
          for (int d = 0; d < comps; ++d) {
            const double v = contribution(s.dist.cell_global[b.first_cell + c], a, d);
            if (gathered.empty() || gathered[node])
              corner[((static_cast<std::size_t>(b.first_cell) + c) * n + a) * comps + d] = v;
            else
              (*nodal)[static_cast<std::size_t>(node) * 3 + d] += v;
          }
        }
  }
}

TEST(BoundaryCells, SubsetsTileTheCellsAndBoundaryCellsAreThoseOnSharedNodes) {
  for (int dim : {2, 3}) {
    for (const bool reorder : {false, true}) {
      const Split s = make_split(dim, dim == 2 ? 17 : 6, reorder);
      std::vector<std::uint8_t> shared(s.model.num_nodes, 0);
      for (std::int32_t i : s.dist.shared_nodes) shared[i] = 1;
      if (s.dist.size > 1) {
        EXPECT_FALSE(s.dist.shared_nodes.empty());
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

TEST(NodalSum, EveryCopyOfEveryNodeHasTheSerialBits) {
  for (int dim : {2, 3}) {
    for (const bool reorder : {false, true}) {
      const Split s = make_split(dim, dim == 2 ? 17 : 6, reorder);
      NodalSum sum = make_sum(s);
      const int n = nodes_per_cell(s.global.kind);
      // As in a time step: corners only on the interface, direct adds elsewhere. That needs the boundary cells
      // first (reorder); without it every node is gathered.
      const std::vector<std::uint8_t> gathered =
          reorder && s.dist.size > 1 ? sum.interface_flags() : std::vector<std::uint8_t>(s.model.num_nodes, 1);
      if (s.dist.size > 1) {
        std::size_t on_interface = 0;
        for (std::uint8_t g : sum.interface_flags()) on_interface += g;
        EXPECT_GT(on_interface, s.dist.shared_nodes.size());
        // In 2D (17 × 20 cells) most nodes are inside a part; the small 3D box is all interface.
        if (dim == 2) {
          EXPECT_LT(on_interface, static_cast<std::size_t>(s.model.num_nodes) / 2);
        }
      }
      for (int comps = 1; comps <= 3; ++comps) {
        // Own terms at owned nodes; a copy that another rank owns holds garbage, which the sum must ignore.
        std::vector<double> f(static_cast<std::size_t>(s.model.num_nodes) * 3, -7.0);
        for (int i = 0; i < s.model.num_nodes; ++i)
          for (int d = 0; d < comps; ++d) f[i * 3 + d] = s.dist.node_owned[i] ? own_term(s.dist.node_global[i], d) : 1e30;
        // Overlapped: the interior corners are written while the exchange is in flight.
        std::vector<double> corner(static_cast<std::size_t>(s.model.num_cells) * n * comps, 0.0);
        write_corners(s, CellSubset::boundary, comps, corner, gathered, &f);
        sum.begin(corner.data(), f.data(), comps, 3);
        write_corners(s, CellSubset::interior, comps, corner, gathered, &f);
        sum.finish(corner.data(), f.data(), comps, 3,
                   gathered == sum.interface_flags() ? NodalSum::Scope::interface : NodalSum::Scope::all);
        // Serial expectation over the whole global mesh: own term, then the cells in global order.
        std::vector<double> expected(static_cast<std::size_t>(s.global.num_nodes()) * 3, -7.0);
        for (int g = 0; g < s.global.num_nodes(); ++g)
          for (int d = 0; d < comps; ++d) expected[g * 3 + d] = own_term(g, d);
        std::int64_t cell = 0;
        for (const CellBlock& b : s.global.blocks)
          for (int c = 0; c < b.num_cells(s.global.kind); ++c, ++cell)
            for (int a = 0; a < n; ++a)
              for (int d = 0; d < comps; ++d)
                expected[static_cast<std::size_t>(b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]) * 3 + d] +=
                    contribution(cell, a, d);
        std::int64_t mismatched = 0;
        for (int i = 0; i < s.model.num_nodes; ++i)
          for (int d = 0; d < 3; ++d)
            mismatched += std::memcmp(&f[i * 3 + d], &expected[s.dist.node_global[i] * 3 + d], sizeof(double)) != 0;
        EXPECT_EQ(mismatched, 0) << "dim " << dim << ", reorder " << reorder << ", " << comps << " components";
      }
    }
  }
}

TEST(NodalSum, AsCornerSumIsTheSameSum) {
  const Split s = make_split(2, 11, true);
  NodalSum sum = make_sum(s);
  std::vector<double> corner(static_cast<std::size_t>(s.model.num_cells) * 4, 0.0);
  write_corners(s, CellSubset::all, 1, corner);
  std::vector<double> a(s.model.num_nodes, 0.0), b(s.model.num_nodes, 0.0);
  sum.sum(corner.data(), a.data(), 1, 1);
  sum.as_corner_sum()(corner.data(), 1, b.data(), 1);
  EXPECT_EQ(a, b);
  double total = 0.0;  // Σ over owned nodes = Σ over every corner of the mesh (a partition of unity check)
  for (int i : s.dist.owned_nodes) total += a[i];
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  double expected = 0.0;
  for (int c = 0; c < s.global.num_cells(); ++c)
    for (int k = 0; k < 4; ++k) expected += contribution(c, k, 0);
  EXPECT_NEAR(total, expected, 1e-12 * s.global.num_cells());
}

TEST(NodalSum, OneExchangeAtATime) {
  // The pairing rules hold on any rank count (on one rank the exchange itself is empty).
  const Split s = make_split(2, 9, true);
  NodalSum sum = make_sum(s);
  std::vector<double> f(static_cast<std::size_t>(s.model.num_nodes) * 3, 1.0);
  std::vector<double> corner(static_cast<std::size_t>(s.model.num_cells) * 4 * 3, 1.0);
  sum.begin(corner.data(), f.data(), 3, 3);
  EXPECT_THROW(sum.begin(corner.data(), f.data(), 3, 3), std::logic_error);
  EXPECT_THROW(sum.finish(corner.data(), f.data(), 1, 3), std::logic_error);
  sum.finish(corner.data(), f.data(), 3, 3);
  EXPECT_THROW(sum.finish(corner.data(), f.data(), 3, 3), std::logic_error) << "finish without begin";
  EXPECT_THROW(sum.begin(corner.data(), f.data(), 4, 3), std::logic_error);
}

}  // namespace
}  // namespace meniscus
