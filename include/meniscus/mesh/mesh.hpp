// SPDX-License-Identifier: MIT
// The mesh as the solver sees it: flat, 0-based, one cell kind per mesh.
//
// gmsh physical groups name everything the deck refers to:
//   - groups of the mesh dimension   → cell blocks (each gets a material and element options),
//   - groups of dimension − 1        → facet sets (boundary conditions, loads) and, with their nodes, node sets,
//   - lower-dimensional groups       → node sets (ties, point constraints, probes).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace meniscus {

enum class CellKind : std::uint8_t { quad4, hex8 };

inline constexpr int nodes_per_cell(CellKind k) { return k == CellKind::quad4 ? 4 : 8; }
inline constexpr int nodes_per_facet(CellKind k) { return k == CellKind::quad4 ? 2 : 4; }
inline constexpr int dimension(CellKind k) { return k == CellKind::quad4 ? 2 : 3; }
inline const char* to_string(CellKind k) { return k == CellKind::quad4 ? "quad4" : "hex8"; }

/// Cells of one physical group. Node order is gmsh's (counter-clockwise quad; hex bottom face then top face).
struct CellBlock {
  std::string name;                    ///< physical group name
  int first_cell = 0;                  ///< global index of this block's first cell (blocks are concatenated)
  std::vector<std::int32_t> cells_to_nodes;  ///< flat, nodes_per_cell(kind) per cell
  std::vector<std::int64_t> source_ids;      ///< gmsh element tags, for error messages
  int num_cells(CellKind k) const { return static_cast<int>(cells_to_nodes.size()) / nodes_per_cell(k); }
};

/// Boundary facets (edges of quads, faces of hexes) of one physical group, with outward orientation.
struct FacetSet {
  std::string name;
  std::vector<std::int32_t> facets_to_nodes;  ///< flat, nodes_per_facet(kind) per facet; outward normal by right hand
  std::vector<std::int32_t> facets_to_cells;  ///< global index of the cell each facet bounds
};

struct NodeSet {
  std::string name;
  std::vector<std::int32_t> nodes;  ///< sorted, unique
};

struct Mesh {
  CellKind kind = CellKind::quad4;
  std::vector<double> coordinates;  ///< x y z per node, metres (z = 0 in 2D)
  std::vector<std::int64_t> node_source_ids;  ///< gmsh node tags, for error messages
  std::vector<CellBlock> blocks;
  std::vector<FacetSet> facet_sets;
  std::vector<NodeSet> node_sets;  ///< every facet set also appears here by its name

  int dim() const { return dimension(kind); }
  int num_nodes() const { return static_cast<int>(coordinates.size() / 3); }
  int num_cells() const {
    int n = 0;
    for (const auto& b : blocks) n += b.num_cells(kind);
    return n;
  }
  const CellBlock* find_block(const std::string& name) const {
    for (const auto& b : blocks) if (b.name == name) return &b;
    return nullptr;
  }
  const FacetSet* find_facet_set(const std::string& name) const {
    for (const auto& s : facet_sets) if (s.name == name) return &s;
    return nullptr;
  }
  const NodeSet* find_node_set(const std::string& name) const {
    for (const auto& s : node_sets) if (s.name == name) return &s;
    return nullptr;
  }
};

}  // namespace meniscus
