// SPDX-License-Identifier: MIT
// Group lookup by name with errors that list the available names (a typo in the deck is the usual cause).
#include "meniscus/mesh/mesh_groups.hpp"

#include <fmt/format.h>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

template <class Groups>
std::string names_of(const Groups& groups) {
  std::string out;
  for (const auto& g : groups) out += (out.empty() ? "" : ", ") + g.name;
  return out.empty() ? "none" : out;
}

template <class Group, class Groups>
const Group& require(const Groups& groups, const std::string& name, const std::string& where, const char* what) {
  for (const auto& g : groups)
    if (g.name == name) return g;
  throw InputError(fmt::format("{}: the mesh has no {} '{}' ({}s: {})", where, what, name, what, names_of(groups)));
}

}  // namespace

const CellBlock& require_block(const Mesh& mesh, const std::string& name, const std::string& where) {
  return require<CellBlock>(mesh.blocks, name, where, "cell block");
}
const FacetSet& require_facet_set(const Mesh& mesh, const std::string& name, const std::string& where) {
  return require<FacetSet>(mesh.facet_sets, name, where, "facet set");
}
const NodeSet& require_node_set(const Mesh& mesh, const std::string& name, const std::string& where) {
  return require<NodeSet>(mesh.node_sets, name, where, "node set");
}

}  // namespace meniscus
