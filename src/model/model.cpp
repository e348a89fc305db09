// SPDX-License-Identifier: MIT
#include "meniscus/model/model.hpp"

#include <algorithm>

namespace meniscus {
namespace {

/// Per node: Σ of the entries' values (comps each) over every rank's facets, kept at the nodes this rank owns.
void lump_entries(const Model& m, const CornerSum& sum, const std::vector<std::int32_t>& corners,
                  const std::vector<double>& values, int comps, std::vector<std::int32_t>& nodes,
                  std::vector<double>& totals) {
  const std::vector<std::int32_t> corner_nodes = model_corner_nodes(m);
  std::vector<double> corner(corner_nodes.size() * comps, 0.0);
  std::vector<std::uint8_t> touched(m.num_nodes, 0);
  for (std::size_t e = 0; e < corners.size(); ++e) {
    // Two facets of one cell can share a node (a corner cell): they add into the same slot, in facet order.
    for (int c = 0; c < comps; ++c) corner[static_cast<std::size_t>(corners[e]) * comps + c] += values[e * comps + c];
    touched[corner_nodes[corners[e]]] = 1;
  }
  std::vector<double> nodal(static_cast<std::size_t>(m.num_nodes) * comps, 0.0);
  sum(corner.data(), comps, nodal.data(), comps);
  nodes.clear();
  totals.clear();
  for (int i = 0; i < m.num_nodes; ++i) {
    if (!touched[i] || !m.node_owned[i]) continue;
    nodes.push_back(i);
    for (int c = 0; c < comps; ++c) totals.push_back(nodal[static_cast<std::size_t>(i) * comps + c]);
  }
}

}  // namespace

CornerSum local_corner_sum(const Model& m) {
  return [&m](const double* corner, int comps, double* nodal, int stride) {
    add_corners(m.node_corners, corner, comps, nodal, stride);
  };
}


void lump_cell_masses(Model& m, const CornerSum& sum) {
  const int npe = m.nodes_per_cell();
  std::vector<double> corner(static_cast<std::size_t>(m.num_cells) * npe, 0.0);
  for (const Block& b : m.blocks)
    for (int c = 0; c < b.num_cells(); ++c) {
      const double* w = b.geometry.lumped_weights_of(c);
      double* slot = corner.data() + (static_cast<std::size_t>(b.first_cell) + c) * npe;
      for (int a = 0; a < npe; ++a) slot[a] = b.density * w[a];
    }
  m.capacity.assign(m.num_nodes, 0.0);
  sum(corner.data(), 1, m.capacity.data(), 1);
  m.mass_physical = m.capacity;  // the thermal and the mechanical density are the same ρ
  m.mass = m.mass_physical;
  m.mass_previous = m.mass_physical;
  refresh_inverses(m);
}

void lump_boundary_terms(Model& m, const CornerSum& sum) {
  for (SurfaceHeat& s : m.surface_heat) lump_entries(m, sum, s.entry_corner, s.entry_area, 1, s.nodes, s.area);
  for (PressureLoad& p : m.pressures)
    lump_entries(m, sum, p.entry_corner, p.entry_area_normal, 3, p.nodes, p.area_normal);
}

std::vector<std::int32_t> model_corner_nodes(const Model& m) {
  const int npe = m.nodes_per_cell();
  std::vector<std::int32_t> nodes(static_cast<std::size_t>(m.num_cells) * npe, -1);
  for (const Block& b : m.blocks)
    std::copy(b.cells_to_nodes.begin(), b.cells_to_nodes.end(), nodes.begin() + static_cast<std::ptrdiff_t>(b.first_cell) * npe);
  return nodes;
}

void refresh_inverses(Model& m) {
  m.inverse_mass.resize(m.mass.size());
  m.inverse_capacity.resize(m.capacity.size());
  for (std::size_t i = 0; i < m.mass.size(); ++i) m.inverse_mass[i] = 1.0 / m.mass[i];
  for (std::size_t i = 0; i < m.capacity.size(); ++i) m.inverse_capacity[i] = 1.0 / m.capacity[i];
}

}  // namespace meniscus
