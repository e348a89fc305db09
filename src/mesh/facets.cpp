// SPDX-License-Identifier: MIT
// Facet lookup: all cell facets keyed by their sorted node numbers. A facet that appears once is on the
// boundary of the cell set; twice, it is shared by two cells (interior).
#include "meniscus/mesh/facets.hpp"

#include <algorithm>

namespace meniscus {

FacetIndex::FacetIndex(const Mesh& mesh) : mesh_(&mesh) {
  const int npc = nodes_per_cell(mesh.kind);
  const int nf = facets_per_cell(mesh.kind);
  const int npf = nodes_per_facet(mesh.kind);
  cell_nodes_.reserve(static_cast<std::size_t>(mesh.num_cells()));
  for (const auto& b : mesh.blocks)
    for (int c = 0; c < b.num_cells(mesh.kind); ++c) cell_nodes_.push_back(b.cells_to_nodes.data() + c * npc);

  entries_.reserve(cell_nodes_.size() * static_cast<std::size_t>(nf));
  std::array<std::int32_t, 4> nodes{};
  for (std::size_t c = 0; c < cell_nodes_.size(); ++c) {
    for (int f = 0; f < nf; ++f) {
      const auto local = local_facet_nodes(mesh.kind, f);
      for (int i = 0; i < npf; ++i) nodes[i] = cell_nodes_[c][local[i]];
      entries_.push_back({key_of(std::span(nodes.data(), npf)), {static_cast<std::int32_t>(c), f}});
    }
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.ref.cell < b.ref.cell;
  });
}

FacetIndex::Key FacetIndex::key_of(std::span<const std::int32_t> nodes) const {
  // At most four entries: an insertion sort (std::sort on a partial std::array trips GCC 12's -Warray-bounds).
  Key k{-1, -1, -1, -1};
  const std::size_t n = std::min<std::size_t>(nodes.size(), 4);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = i;
    for (; j > 0 && k[j - 1] > nodes[i]; --j) k[j] = k[j - 1];
    k[j] = nodes[i];
  }
  return k;
}

std::pair<std::vector<FacetIndex::Entry>::const_iterator, std::vector<FacetIndex::Entry>::const_iterator>
FacetIndex::range(const Key& key) const {
  return std::equal_range(entries_.begin(), entries_.end(), Entry{key, {}},
                          [](const Entry& a, const Entry& b) { return a.key < b.key; });
}

int FacetIndex::count(std::span<const std::int32_t> nodes) const {
  const auto [lo, hi] = range(key_of(nodes));
  return static_cast<int>(hi - lo);
}

std::optional<FacetRef> FacetIndex::find_boundary(std::span<const std::int32_t> nodes) const {
  const auto [lo, hi] = range(key_of(nodes));
  if (hi - lo != 1) return std::nullopt;
  return lo->ref;
}

std::array<std::int32_t, 4> FacetIndex::facet_nodes(FacetRef f) const {
  std::array<std::int32_t, 4> out{-1, -1, -1, -1};
  const auto local = local_facet_nodes(mesh_->kind, f.local);
  for (int i = 0; i < nodes_per_facet(mesh_->kind); ++i) out[i] = cell_nodes_[f.cell][local[i]];
  return out;
}

}  // namespace meniscus
