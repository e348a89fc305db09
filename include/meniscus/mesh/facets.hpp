// SPDX-License-Identifier: MIT
// Cell facets (quad4 edges, hex8 faces) with outward orientation, and a lookup from facet nodes to the
// boundary facet of the cell set that they form.
//
// Orientation (right-hand rule): in 2D the edge (a, b) has outward normal (y_b − y_a, −(x_b − x_a)); in 3D the
// face (a, b, c, d) has outward normal along (x_b − x_a) × (x_c − x_b). This holds for every cell with a
// positive Jacobian (check_cells), whatever order the facet had in the mesh file.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

inline constexpr int facets_per_cell(CellKind k) { return k == CellKind::quad4 ? 4 : 6; }

/// Local node numbers of facet f of a cell, outward order; nodes_per_facet(k) entries are used.
inline constexpr std::array<int, 4> local_facet_nodes(CellKind k, int f) {
  constexpr std::array<std::array<int, 4>, 4> quad{{{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 3, -1, -1}, {3, 0, -1, -1}}};
  constexpr std::array<std::array<int, 4>, 6> hex{
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  return k == CellKind::quad4 ? quad[f] : hex[f];
}

/// A facet of one cell: global cell index and local facet number.
struct FacetRef {
  std::int32_t cell = 0;
  int local = 0;
};

/// Every facet of every cell, sorted by its node set, so that a facet given by its nodes (any order) is found
/// in O(log n) and classified as boundary (one owner) or interior (two owners).
class FacetIndex {
 public:
  explicit FacetIndex(const Mesh& mesh);

  /// The owner of the boundary facet with these nodes; nullopt when no cell has it or when two cells share it.
  std::optional<FacetRef> find_boundary(std::span<const std::int32_t> nodes) const;
  /// How many cells have a facet with these nodes (0, 1 or 2 in a conforming mesh).
  int count(std::span<const std::int32_t> nodes) const;

  /// Outward-ordered global nodes of a cell's facet.
  std::array<std::int32_t, 4> facet_nodes(FacetRef f) const;

 private:
  using Key = std::array<std::int32_t, 4>;
  struct Entry {
    Key key;
    FacetRef ref;
  };
  Key key_of(std::span<const std::int32_t> nodes) const;
  std::pair<std::vector<Entry>::const_iterator, std::vector<Entry>::const_iterator> range(const Key& key) const;

  const Mesh* mesh_;
  std::vector<Entry> entries_;  ///< sorted by key
  std::vector<const std::int32_t*> cell_nodes_;  ///< per global cell, its connectivity
};

}  // namespace meniscus
