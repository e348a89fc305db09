// SPDX-License-Identifier: MIT
// The deck's group names checked against the mesh's physical groups, before any solver object exists.
//
// What each entity needs (mesh.hpp explains how gmsh groups become cell blocks, facet sets and node sets):
//   [[block]]                                   → a cell group (the mesh dimension); every cell group needs one
//   thermal flux / convection, mechanical pressure → a facet set (boundary of the mesh dimension − 1)
//   thermal temperature, fixed / displacement / velocity / tie / symmetry → any node set (facet sets are node sets
//   too); a symmetry group must also be planar with the given normal
// and the options that only make sense in one dimension: `plane` and no z component on 2D meshes; local time
// (`leading_edge`) only on 3D meshes, with every node reaching the meniscus at t ≥ 0. Where each mold starts
// against the strand is checked in mold_placement.hpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

/// A symmetry group must lie on one plane with the given normal: the spread of n·x over its nodes within 1e-6
/// of the mesh size (a curved or misplaced group would be squeezed flat by the constraint).
void require_planar(const Mesh& mesh, const MechanicalBc& bc, const SourceRef& where) {
  const NodeSet* ns = mesh.find_node_set(bc.group);
  if (mesh.dim() == 2 && bc.normal[2] != 0.0) fail(where, "has a z component on a 2D mesh");
  double lo = 1e300, hi = -1e300, size = 0.0;
  int lo_node = 0, hi_node = 0;
  for (std::size_t i = 0; i * 3 < mesh.coordinates.size(); ++i)
    for (int d = 0; d < 3; ++d) size = std::max(size, std::abs(mesh.coordinates[i * 3 + d]));
  for (int node : ns->nodes) {
    const double* x = &mesh.coordinates[static_cast<std::size_t>(node) * 3];
    const double p = x[0] * bc.normal[0] + x[1] * bc.normal[1] + x[2] * bc.normal[2];
    if (p < lo) lo = p, lo_node = node;
    if (p > hi) hi = p, hi_node = node;
  }
  if (hi - lo > 1e-6 * size)
    fail(where, fmt::format("the nodes of '{}' do not lie on one plane with this normal: nodes {} and {} are {:.3g} m "
                            "apart along it", bc.group, mesh.node_source_ids.empty() ? lo_node : mesh.node_source_ids[lo_node],
                            mesh.node_source_ids.empty() ? hi_node : mesh.node_source_ids[hi_node], hi - lo));
}

/// A tie sets one acceleration for all its nodes after the mirror planes are projected out (mechanics/
/// nodal_update.hpp), which would undo a plane that is not a coordinate plane at a node that has both.
void refuse_ties_on_skew_planes(const Deck& deck, const Mesh& mesh) {
  for (const MechanicalBc& tie : deck.mechanical_bcs) {
    if (tie.kind != MechanicalBcKind::tie) continue;
    const NodeSet* tn = mesh.find_node_set(tie.group);
    for (const MechanicalBc& sym : deck.mechanical_bcs) {
      if (sym.kind != MechanicalBcKind::symmetry) continue;
      bool coordinate_plane = false;
      for (int d = 0; d < 3; ++d) coordinate_plane = coordinate_plane || std::abs(sym.normal[d]) == 1.0;
      if (coordinate_plane) continue;
      const NodeSet* sn = mesh.find_node_set(sym.group);
      for (int node : tn->nodes)
        if (std::binary_search(sn->nodes.begin(), sn->nodes.end(), node))
          fail(tie.where, fmt::format("the tie on '{}' holds node {}, which also lies on the skew symmetry plane "
                                      "'{}' ({}); a tie cannot keep a plane that is not a coordinate plane: fix "
                                      "that node, or tie another group",
                                      tie.group, mesh.node_source_ids.empty() ? node : mesh.node_source_ids[node],
                                      sym.group, sym.normal_where.str()));
    }
  }
}

/// The same place, another key of the same table: `block[0].group` → `block[0].plane`.
SourceRef sibling(SourceRef where, std::string_view key) {
  const auto dot = where.key.rfind('.');
  where.key = (dot == std::string::npos ? std::string{} : where.key.substr(0, dot + 1)) + std::string(key);
  return where;
}

/// A node of `group` whose local time would be negative (below the leading edge, z > leading_edge), or a 2D mesh.
void require_local_time(const Mesh& mesh, const LocalTime& lt, const std::string& group, const SourceRef& where) {
  if (mesh.dim() != 3) fail(where, "local time applies to a 3D piece of strand; this mesh is 2D");
  const NodeSet* ns = mesh.find_node_set(group);
  if (!ns) return;
  for (int node : ns->nodes) {
    const double z = mesh.coordinates[static_cast<std::size_t>(node) * 3 + 2];
    if (z > lt.leading_edge + 1e-9)
      fail(where, fmt::format("node {} of '{}' lies below the leading edge (z = {} m > {} m): every node must "
                              "reach the meniscus at t ≥ 0", mesh.node_source_ids.empty() ? node : mesh.node_source_ids[node],
                              group, z, lt.leading_edge));
  }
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
    if (bc.kind == MechanicalBcKind::symmetry) require_planar(mesh, bc, bc.normal_where);
    if (bc.components[2] && mesh.dim() == 2)
      fail(sibling(bc.where, "components"), "component z on a 2D mesh (only x and y exist)");
  }
  refuse_ties_on_skew_planes(deck, mesh);
  for (const auto& c : deck.contacts) {
    require_facets(mesh, c.where, c.group, "a mold contact");
    if (c.local_time.active) require_local_time(mesh, c.local_time, c.group, sibling(c.where, "leading_edge"));
  }
  for (const auto& bc : deck.mechanical_bcs)
    if (bc.local_time.active) require_local_time(mesh, bc.local_time, bc.group, sibling(bc.where, "leading_edge"));
}

}  // namespace meniscus
