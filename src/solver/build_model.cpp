// SPDX-License-Identifier: MIT
// Deck + Mesh → Model: resolve groups to node/DOF lists, precompute geometry, allocate every array once.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/reference_cell.hpp"
#include "meniscus/solver/build_model.hpp"

namespace meniscus {
namespace {

ThermalMaterial make_thermal_material(const MaterialConfig& m) {
  ThermalMaterial t;
  t.name = m.name;
  t.density = m.thermal.density;
  t.solidus = m.thermal.solidus;
  t.liquidus = m.thermal.liquidus;
  t.latent_slope = m.thermal.liquidus > m.thermal.solidus
                       ? m.thermal.latent_heat / (m.thermal.liquidus - m.thermal.solidus)
                       : 0.0;
  t.conductivity = m.thermal.conductivity;
  t.enthalpy = m.thermal.enthalpy;
  t.liquid_fraction = m.thermal.liquid_fraction;
  if (!t.enthalpy.is_increasing())
    throw InputError(m.where.str() + ": enthalpy of material '" + m.name + "' must increase strictly with T");
  t.temperature_of_enthalpy = t.enthalpy.inverse();
  return t;
}

BlockMaterial make_block_material(const MaterialConfig& m, std::size_t points) {
  if (m.model == MaterialModel::steel) {
    MaterialPoints<Steel> mp{Steel::make_params(m), {}, {}};
    mp.old_state.assign(points, Steel::State{});
    mp.new_state = mp.old_state;
    return mp;
  }
  MaterialPoints<ElasticPlastic> mp{ElasticPlastic::make_params(m), {}, {}};
  mp.old_state.assign(points, ElasticPlastic::State{});
  mp.new_state = mp.old_state;
  return mp;
}

const NodeSet& node_set(const Mesh& mesh, const std::string& name, const SourceRef& where) {
  if (const NodeSet* s = mesh.find_node_set(name)) return *s;
  throw InputError(where.str() + ": no node set or boundary group '" + name + "' in the mesh");
}

const FacetSet& facet_set(const Mesh& mesh, const std::string& name, const SourceRef& where) {
  if (const FacetSet* s = mesh.find_facet_set(name)) return *s;
  throw InputError(where.str() + ": no boundary (facet) group '" + name + "' in the mesh");
}

/// Lumped facet integrals ∫ N_a dA and ∫ N_a n dA (outward) for every facet node, in facet order, with the
/// node's corner slot in the facet's cell.
void integrate_facets(const Mesh& mesh, const FacetSet& fs, const std::vector<std::int32_t>& corner_nodes,
                      std::vector<std::int32_t>& corners, std::vector<double>& area, std::vector<double>& area_normal) {
  const int nf = nodes_per_facet(mesh.kind), npe = nodes_per_cell(mesh.kind);
  const std::size_t count = fs.facets_to_nodes.size() / nf;
  auto X = [&](int node, int d) { return mesh.coordinates[static_cast<std::size_t>(node) * 3 + d]; };
  for (std::size_t f = 0; f < count; ++f) {
    const std::int32_t* fn = &fs.facets_to_nodes[f * nf];
    if (nf == 2) {
      const double dx = X(fn[1], 0) - X(fn[0], 0), dy = X(fn[1], 1) - X(fn[0], 1);
      const double len = std::hypot(dx, dy);
      for (int a = 0; a < 2; ++a) {
        area.push_back(0.5 * len);
        area_normal.insert(area_normal.end(), {0.5 * dy, -0.5 * dx, 0.0});
      }
    } else {
      double A[4] = {}, An[4][3] = {};
      for (int q = 0; q < 4; ++q) {
        const auto p = shape::gauss_point<2>(q);
        double N[4], dN[8];
        shape::values<2>(p.data(), N);
        shape::reference_gradients<2>(p.data(), dN);
        double t1[3] = {}, t2[3] = {};
        for (int a = 0; a < 4; ++a)
          for (int d = 0; d < 3; ++d) {
            t1[d] += X(fn[a], d) * dN[a * 2];
            t2[d] += X(fn[a], d) * dN[a * 2 + 1];
          }
        const double n[3] = {t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2],
                             t1[0] * t2[1] - t1[1] * t2[0]};
        const double jac = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int a = 0; a < 4; ++a) {
          A[a] += N[a] * jac;
          for (int d = 0; d < 3; ++d) An[a][d] += N[a] * n[d];
        }
      }
      for (int a = 0; a < 4; ++a) {
        area.push_back(A[a]);
        area_normal.insert(area_normal.end(), {An[a][0], An[a][1], An[a][2]});
      }
    }
    for (int a = 0; a < nf; ++a) {
      const std::int32_t cell = fs.facets_to_cells[f];
      int k = 0;
      while (k < npe && corner_nodes[static_cast<std::size_t>(cell) * npe + k] != fn[a]) ++k;
      if (k == npe) throw InputError("facet " + std::to_string(f) + " of '" + fs.name + "' is not a face of its cell");
      corners.push_back(cell * npe + k);
    }
  }
}

}  // namespace

Model build_model(const Deck& deck, const Mesh& mesh) {
  Model m;
  m.dim = mesh.dim();
  m.num_nodes = mesh.num_nodes();
  m.num_cells = mesh.num_cells();
  m.x = mesh.coordinates;
  const std::size_t n3 = static_cast<std::size_t>(m.num_nodes) * 3;
  m.u.assign(n3, 0.0);
  m.v.assign(n3, 0.0);
  m.a.assign(n3, 0.0);
  m.f.assign(n3, 0.0);
  m.dof_constrained.assign(n3, 0);
  m.mass.assign(m.num_nodes, 0.0);
  m.mass_physical.assign(m.num_nodes, 0.0);
  m.capacity.assign(m.num_nodes, 0.0);
  m.heat.assign(m.num_nodes, 0.0);
  m.node_material.assign(m.num_nodes, -1);
  m.temperature_fixed.assign(m.num_nodes, 0);

  for (const auto& mc : deck.materials) m.thermal_materials.push_back(make_thermal_material(mc));

  bool any_gps = false;
  for (const auto& bc : deck.blocks) {
    const CellBlock* cb = mesh.find_block(bc.group);
    if (!cb) throw InputError(bc.where.str() + ": no cell group '" + bc.group + "' in the mesh");
    const MaterialConfig* mc = deck.find_material(bc.material);
    if (!mc) throw InputError(bc.where.str() + ": unknown material '" + bc.material + "'");
    Block b;
    b.name = bc.group;
    b.integration = bc.integration;
    b.plane = bc.plane;
    b.hourglass_stiffness = bc.hourglass_stiffness;
    b.skip_liquid = bc.skip_liquid;
    b.first_cell = cb->first_cell;
    b.cells_to_nodes = cb->cells_to_nodes;
    b.source_ids = cb->source_ids;
    b.geometry = build_element_geometry(mesh, *cb, bc.integration);
    b.thermal_material = static_cast<int>(mc - deck.materials.data());
    b.density = mc->thermal.density;
    const int nc = b.geometry.cells;
    b.material = make_block_material(*mc, static_cast<std::size_t>(nc) * b.geometry.points);
    b.stress.assign(static_cast<std::size_t>(nc) * 6, 0.0);
    b.lame_lambda.assign(nc, 0.0);
    b.lame_mu.assign(nc, 0.0);
    b.scaled_density.assign(nc, b.density);
    b.liquid.assign(nc, 0);
    for (std::int32_t node : b.cells_to_nodes)
      if (m.node_material[node] < 0) m.node_material[node] = b.thermal_material;
    any_gps = any_gps || (m.dim == 2 && bc.plane == PlaneMode::generalized_plane_strain);
    m.blocks.push_back(std::move(b));
  }
  for (int i = 0; i < m.num_nodes; ++i)
    if (m.node_material[i] < 0)
      throw InputError("mesh node " + std::to_string(mesh.node_source_ids.empty() ? i : mesh.node_source_ids[i]) +
                       " belongs to no block of the deck (every cell group must have a [[block]])");
  // Corner slots of every cell (the model's cell numbering is the mesh's), summed per node in cell order.
  const std::vector<std::int32_t> corner_nodes = model_corner_nodes(m);
  m.node_corners = make_corner_gather(corner_nodes, m.num_nodes, m.nodes_per_cell());
  const CornerSum local = local_corner_sum(m);
  m.node_owned.assign(m.num_nodes, 1);  // a distributed run marks its shared, not-owned nodes
  lump_cell_masses(m, local);
  m.out_of_plane.active = any_gps;

  m.T.assign(m.num_nodes, deck.initial.temperature);
  m.H.resize(m.num_nodes);
  for (int i = 0; i < m.num_nodes; ++i) m.H[i] = m.thermal_materials[m.node_material[i]].enthalpy(m.T[i]);

  for (const auto& bc : deck.thermal_bcs) {
    if (bc.kind == ThermalBcKind::temperature) {
      FixedTemperature ft{node_set(mesh, bc.group, bc.where).nodes, bc.value};
      for (int node : ft.nodes) m.temperature_fixed[node] = 1;
      m.fixed_temperatures.push_back(std::move(ft));
    } else {
      SurfaceHeat sh;
      sh.kind = bc.kind;
      std::vector<double> an;
      integrate_facets(mesh, facet_set(mesh, bc.group, bc.where), corner_nodes, sh.entry_corner, sh.entry_area, an);
      sh.value = bc.value;
      sh.h = bc.h;
      sh.ambient = bc.ambient;
      m.surface_heat.push_back(std::move(sh));
    }
  }
  std::map<int, std::vector<std::array<double, 3>>> skew_normals;  // node → normals of its skew planes
  for (const auto& bc : deck.mechanical_bcs) {
    if (bc.kind == MechanicalBcKind::pressure) {
      PressureLoad p;
      std::vector<double> area;
      integrate_facets(mesh, facet_set(mesh, bc.group, bc.where), corner_nodes, p.entry_corner, area,
                       p.entry_area_normal);
      p.value = bc.value;
      p.local_time = bc.local_time;
      m.pressures.push_back(std::move(p));
      continue;
    }
    const NodeSet& ns = node_set(mesh, bc.group, bc.where);
    if (bc.kind == MechanicalBcKind::symmetry) {
      // A plane along a coordinate axis is the same as `fixed` on that component, done exactly that way.
      int axis = -1;
      for (int d = 0; d < 3; ++d)
        if (std::abs(bc.normal[d]) == 1.0) axis = d;
      if (axis >= 0) {
        KinematicBc k{MechanicalBcKind::fixed, {}, {}};
        for (int node : ns.nodes) {
          k.dofs.push_back(node * 3 + axis);
          m.dof_constrained[static_cast<std::size_t>(node) * 3 + axis] = 1;
        }
        m.kinematic_bcs.push_back(std::move(k));
      } else {
        for (int node : ns.nodes) skew_normals[node].push_back(bc.normal);
      }
      continue;
    }
    for (int d = 0; d < 3; ++d) {
      if (!bc.components[d]) continue;
      if (d >= m.dim)
        throw InputError(bc.where.str() + ": component z does not exist in a 2D model (use the block's plane mode)");
      if (bc.kind == MechanicalBcKind::tie) {
        Tie tie;
        tie.nodes = ns.nodes;
        tie.component = d;
        m.ties.push_back(std::move(tie));
        continue;
      }
      KinematicBc k{bc.kind, {}, bc.value};
      for (int node : ns.nodes) {
        k.dofs.push_back(node * 3 + d);
        m.dof_constrained[static_cast<std::size_t>(node) * 3 + d] = 1;
      }
      m.kinematic_bcs.push_back(std::move(k));
    }
  }
  // 2D: the z components do not exist; keep them constrained at zero.
  if (m.dim == 2)
    for (int i = 0; i < m.num_nodes; ++i) m.dof_constrained[static_cast<std::size_t>(i) * 3 + 2] = 1;
  // Skew mirror planes, per node: Gram–Schmidt of the normals against the node's constrained axes and each other.
  for (const auto& [node, normals] : skew_normals) {
    SkewConstraint c;
    c.node = node;
    for (std::array<double, 3> q : normals) {
      for (int d = 0; d < 3; ++d)
        if (m.dof_constrained[static_cast<std::size_t>(node) * 3 + d]) q[d] = 0.0;
      for (int k = 0; k < c.count; ++k) {
        const double qk = q[0] * c.q[k][0] + q[1] * c.q[k][1] + q[2] * c.q[k][2];
        for (int d = 0; d < 3; ++d) q[d] -= qk * c.q[k][d];
      }
      const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      if (len < 1e-9) continue;  // already implied by the other constraints
      for (int d = 0; d < 3; ++d) q[d] /= len;
      c.q[c.count++] = q;
    }
    if (c.count > 0) m.skew_constraints.push_back(c);
  }
  lump_boundary_terms(m, local);
  return m;
}

}  // namespace meniscus

namespace meniscus {

void resolve_tie_constraints(const Deck& deck, const Mesh& mesh, Model& m) {
  // Whether a tie contains a kinematically constrained node is decided on the global mesh, so that every rank
  // agrees even when the constrained node lives elsewhere. The tie then follows that boundary condition.
  std::size_t k = 0;
  for (const MechanicalBc& tie : deck.mechanical_bcs) {
    if (tie.kind != MechanicalBcKind::tie) continue;
    const NodeSet* tn = mesh.find_node_set(tie.group);
    for (int d = 0; d < 3; ++d) {
      if (!tie.components[d]) continue;
      Tie& t = m.ties.at(k++);
      for (const MechanicalBc& bc : deck.mechanical_bcs) {
        if (bc.kind == MechanicalBcKind::tie || bc.kind == MechanicalBcKind::pressure || !bc.components[d]) continue;
        const NodeSet* bn = mesh.find_node_set(bc.group);
        bool overlap = false;
        for (int node : tn->nodes) overlap = overlap || std::binary_search(bn->nodes.begin(), bn->nodes.end(), node);
        if (overlap) {
          t.constrained = true;
          t.kind = bc.kind;
          t.value = bc.value;
          break;
        }
      }
    }
  }
}

}  // namespace meniscus
