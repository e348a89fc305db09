// SPDX-License-Identifier: MIT
#include "meniscus/solver/output_fields.hpp"

#include <algorithm>
#include <array>
#include <string_view>

#include "meniscus/mechanics/stress_measures.hpp"
#include "meniscus/solver/output_rows.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr const char* principal_names[] = {"principal_stress_1", "principal_stress_2", "principal_stress_3"};


}  // namespace

std::vector<double> cell_stress(const Model& m) {
  std::vector<double> s(static_cast<std::size_t>(m.num_cells) * 6, 0.0);
  for (const Block& b : m.blocks)
    std::copy(b.stress.begin(), b.stress.end(), s.begin() + static_cast<std::ptrdiff_t>(b.first_cell) * 6);
  return s;
}

std::vector<double> cell_temperature(const Model& m) {
  std::vector<double> t(m.num_cells, 0.0);
  for (const Block& b : m.blocks) {
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.geometry.cells; ++c) {
      const std::int32_t* conn = b.nodes_of(c);
      double s = 0.0;
      for (int a = 0; a < n; ++a) s += m.T[conn[a]];
      t[b.first_cell + c] = s / n;
    }
  }
  return t;
}

std::vector<double> cell_liquid_fraction(const Model& m) {
  std::vector<double> t = cell_temperature(m);
  for (const Block& b : m.blocks) {
    const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
    for (int c = 0; c < b.geometry.cells; ++c) t[b.first_cell + c] = mat.liquid_fraction(t[b.first_cell + c]);
  }
  return t;
}

void OutputFields::collect(const Simulation& sim, const OutputConfig& out, bool for_probes) {
  const Model& m = sim.model();
  fields.clear();
  auto add = [&](const char* name, const std::vector<double>& local, int comps, bool on_cells) {
    Field f{name, comps, on_cells, {}, {}};
    f.block = on_cells ? sim.output_rows().cell_field(local, comps) : sim.output_rows().node_field(local, comps);
    if (for_probes)
      f.whole = on_cells ? gather_cell_field(sim.comm(), sim.distribution(), sim.global_mesh(), local, comps)
                         : gather_node_field(sim.comm(), sim.distribution(), sim.global_mesh(), local, comps);
    fields.push_back(std::move(f));
  };
  if (out.wants("temperature")) add("temperature", m.T, 1, false);
  if (out.wants("displacement")) add("displacement", m.u, 3, false);
  if (out.wants("velocity")) add("velocity", m.v, 3, false);
  if (out.wants("stress")) add("stress", cell_stress(m), 6, true);
  if (out.wants("von_mises_stress") || out.wants("principal_stress")) {
    std::vector<double> vm;
    std::array<std::vector<double>, 3> principal;
    stress_measures(cell_stress(m), vm, principal);
    if (out.wants("von_mises_stress")) add("von_mises_stress", vm, 1, true);
    if (out.wants("principal_stress"))
      for (int k = 0; k < 3; ++k) add(principal_names[k], principal[k], 1, true);
  }
  std::vector<double> e, l;
  gather_point_outputs(m, e, l);
  if (out.wants("equivalent_plastic_strain")) add("equivalent_plastic_strain", e, 1, true);
  if (out.wants("active_law")) add("active_law", l, 1, true);
  if (out.wants("liquid_fraction")) add("liquid_fraction", cell_liquid_fraction(m), 1, true);
  if (out.wants("gap") || out.wants("contact_pressure")) {
    std::vector<double> g(m.num_nodes, 0.0), p(m.num_nodes, 0.0);
    for (const MoldContact& c : sim.contacts())
      for (std::size_t k = 0; k < c.nodes().size(); ++k) {
        g[c.nodes()[k]] = c.gap()[k];
        p[c.nodes()[k]] = c.pressure()[k];
      }
    if (out.wants("gap")) add("gap", g, 1, false);
    if (out.wants("contact_pressure")) add("contact_pressure", p, 1, false);
  }
  if (out.wants("heat_flux") || out.wants("gap_conductance")) {
    std::vector<double> q(m.num_nodes, 0.0), h(m.num_nodes, 0.0), cq, ch;
    for (const MoldContact& c : sim.contacts()) {
      c.surface_heat(m, sim.time(), cq, ch);
      for (std::size_t k = 0; k < c.nodes().size(); ++k) q[c.nodes()[k]] = cq[k], h[c.nodes()[k]] = ch[k];
    }
    if (out.wants("heat_flux")) add("heat_flux", q, 1, false);
    if (out.wants("gap_conductance")) add("gap_conductance", h, 1, false);
  }
  if (out.wants("mold_normal")) {
    // The mold's unit normal towards the strand at each contact node (of the last add_forces): the local tangent
    // that the tangential stress is rotated to.
    std::vector<double> n(static_cast<std::size_t>(m.num_nodes) * 3, 0.0);
    for (const MoldContact& c : sim.contacts())
      for (std::size_t k = 0; k < c.nodes().size(); ++k)
        for (int d = 0; d < 2; ++d) node3(n, c.nodes()[k])[d] = c.normals()[k * 2 + d];
    add("mold_normal", n, 3, false);
  }
  if (out.wants("mass_scaling")) {
    std::vector<double> ms(m.num_cells, 1.0);
    for (const Block& b : m.blocks)
      for (int c = 0; c < b.num_cells(); ++c) ms[b.first_cell + c] = b.scaled_density[c] / b.density;
    add("mass_scaling", ms, 1, true);
  }
  nodes.clear(), cells.clear(), probe_nodes.clear(), probe_cells.clear();
  for (const Field& f : fields) {
    (f.on_cells ? cells : nodes).push_back({f.name, f.components, f.block});
    (f.on_cells ? probe_cells : probe_nodes).push_back({f.name, f.components, f.whole});
  }
}

}  // namespace meniscus
