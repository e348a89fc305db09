// SPDX-License-Identifier: MIT
#include "meniscus/solver/output_fields.hpp"

#include <algorithm>
#include <string_view>

#include "meniscus/solver/output_rows.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

bool wants(const OutputConfig& out, std::string_view name) {
  return std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end();
}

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
  if (wants(out, "temperature")) add("temperature", m.T, 1, false);
  if (wants(out, "displacement")) add("displacement", m.u, 3, false);
  if (wants(out, "velocity")) add("velocity", m.v, 3, false);
  if (wants(out, "stress")) add("stress", cell_stress(m), 6, true);
  std::vector<double> e, l;
  gather_point_outputs(m, e, l);
  if (wants(out, "equivalent_plastic_strain")) add("equivalent_plastic_strain", e, 1, true);
  if (wants(out, "active_law")) add("active_law", l, 1, true);
  if (wants(out, "liquid_fraction")) add("liquid_fraction", cell_liquid_fraction(m), 1, true);
  if (wants(out, "gap") || wants(out, "contact_pressure")) {
    std::vector<double> g(m.num_nodes, 0.0), p(m.num_nodes, 0.0);
    for (const MoldContact& c : sim.contacts())
      for (std::size_t k = 0; k < c.nodes().size(); ++k) {
        g[c.nodes()[k]] = c.gap()[k];
        p[c.nodes()[k]] = c.pressure()[k];
      }
    if (wants(out, "gap")) add("gap", g, 1, false);
    if (wants(out, "contact_pressure")) add("contact_pressure", p, 1, false);
  }
  if (wants(out, "mass_scaling")) {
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
