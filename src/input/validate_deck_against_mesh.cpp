// SPDX-License-Identifier: MIT
// The deck's group names checked against the mesh's physical groups, before any solver object exists.
//
// What each entity needs (mesh.hpp explains how gmsh groups become cell blocks, facet sets and node sets):
//   [[block]]                                   → a cell group (the mesh dimension); every cell group needs one
//   thermal flux / convection, mechanical pressure → a facet set (boundary of the mesh dimension − 1)
//   thermal temperature, fixed / displacement / velocity / tie → any node set (facet sets are node sets too)
// and the options that only make sense in one dimension: `plane` and no z component on 2D meshes.
#include <fmt/format.h>

#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace meniscus {
namespace {

[[noreturn]] void fail(const SourceRef& where, const std::string& what) {
  throw InputError(fmt::format("{}: {}", where.str(), what));
}

template <class Groups>
std::string names_of(const Groups& groups) {
  std::string s;
  for (const auto& g : groups) s += (s.empty() ? "" : ", ") + g.name;
  return s.empty() ? "none" : s;
}

/// What the mesh does have under `name`, for a message that says why it does not fit.
std::string kind_of(const Mesh& mesh, const std::string& name) {
  if (mesh.find_block(name)) return "a cell group";
  if (mesh.find_facet_set(name)) return "a facet set";
  if (mesh.find_node_set(name)) return "a node set only";
  return "";
}

void require_cells(const Mesh& mesh, const SourceRef& where, const std::string& group) {
  if (mesh.find_block(group)) return;
  const std::string kind = kind_of(mesh, group);
  fail(where, fmt::format("'{}' is {}; a block needs a cell group of the {}D mesh (cell groups: {})", group,
                          kind.empty() ? "not a group of the mesh" : kind, mesh.dim(), names_of(mesh.blocks)));
}

void require_facets(const Mesh& mesh, const SourceRef& where, const std::string& group, std::string_view what) {
  if (mesh.find_facet_set(group)) return;
  const std::string kind = kind_of(mesh, group);
  fail(where, fmt::format("'{}' is {}; {} needs a facet set (facet sets: {})", group,
                          kind.empty() ? "not a group of the mesh" : kind, what, names_of(mesh.facet_sets)));
}

void require_nodes(const Mesh& mesh, const SourceRef& where, const std::string& group) {
  if (mesh.find_node_set(group)) return;
  const std::string kind = kind_of(mesh, group);
  fail(where, fmt::format("'{}' is {}; expected a node set (node sets: {})", group,
                          kind.empty() ? "not a group of the mesh" : kind, names_of(mesh.node_sets)));
}

/// The same place, another key of the same table: `block[0].group` → `block[0].plane`.
SourceRef sibling(SourceRef where, std::string_view key) {
  const auto dot = where.key.rfind('.');
  where.key = (dot == std::string::npos ? std::string{} : where.key.substr(0, dot + 1)) + std::string(key);
  return where;
}

}  // namespace

void validate_deck_against_mesh(const Deck& deck, const Mesh& mesh) {
  for (const auto& b : deck.blocks) {
    require_cells(mesh, b.where, b.group);
    if (b.plane_given && mesh.dim() != 2)
      fail(sibling(b.where, "plane"), fmt::format("applies to 2D meshes only; this mesh is {}D ({})", mesh.dim(),
                                                  to_string(mesh.kind)));
  }
  for (const auto& cells : mesh.blocks) {
    bool covered = false;
    for (const auto& b : deck.blocks) covered = covered || b.group == cells.name;
    if (!covered)
      fail(deck.mesh.where, fmt::format("cell group '{}' of the mesh has no [[block]] (every cell needs a material)",
                                        cells.name));
  }
  for (const auto& bc : deck.thermal_bcs) {
    if (bc.kind == ThermalBcKind::temperature)
      require_nodes(mesh, bc.where, bc.group);
    else
      require_facets(mesh, bc.where, bc.group,
                     bc.kind == ThermalBcKind::flux ? "a flux condition" : "a convection condition");
  }
  for (const auto& bc : deck.mechanical_bcs) {
    if (bc.kind == MechanicalBcKind::pressure) {
      require_facets(mesh, bc.where, bc.group, "a pressure load");
      continue;
    }
    require_nodes(mesh, bc.where, bc.group);
    if (bc.components[2] && mesh.dim() == 2)
      fail(sibling(bc.where, "components"), "component z on a 2D mesh (only x and y exist)");
  }
  for (const auto& c : deck.contacts) require_facets(mesh, c.where, c.group, "a mold contact");
}

}  // namespace meniscus
