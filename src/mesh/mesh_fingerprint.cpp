// SPDX-License-Identifier: MIT
#include "meniscus/mesh/mesh_fingerprint.hpp"

#include "meniscus/core/hash.hpp"

namespace meniscus {

std::uint64_t mesh_fingerprint(const Mesh& mesh) {
  Fnv1a h;
  h.add_value(mesh.kind);
  h.add_array(mesh.coordinates);
  h.add_value(static_cast<std::uint64_t>(mesh.blocks.size()));
  for (const CellBlock& b : mesh.blocks) h.add_text(b.name), h.add_array(b.cells_to_nodes);
  h.add_value(static_cast<std::uint64_t>(mesh.facet_sets.size()));
  for (const FacetSet& s : mesh.facet_sets) h.add_text(s.name), h.add_array(s.facets_to_nodes);
  h.add_value(static_cast<std::uint64_t>(mesh.node_sets.size()));
  for (const NodeSet& s : mesh.node_sets) h.add_text(s.name), h.add_array(s.nodes);
  return h.value();
}

}  // namespace meniscus
