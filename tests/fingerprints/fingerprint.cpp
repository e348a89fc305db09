// SPDX-License-Identifier: MIT
#include "fingerprint.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus::fingerprint {
namespace {

struct Norms {
  double l2 = 0.0, max_abs = 0.0;
};

Norms norms_of(const std::vector<double>& v) {
  Norms n;
  for (double x : v) n.l2 += x * x, n.max_abs = std::max(n.max_abs, std::abs(x));
  n.l2 = std::sqrt(n.l2);
  return n;
}

}  // namespace

std::vector<ShortRun> shipped_cases() {
  return {
      {"weiner_boley_2d", "cases/weiner_boley_2d.toml", {"time.end=0.5"}, {0.25, 0.5}},
      {"weiner_boley_3d", "cases/weiner_boley_3d.toml", {"time.end=0.25"}, {0.1, 0.25}},
      {"solidifying_slab_steel", "cases/solidifying_slab_steel.toml", {"time.end=4.0"}, {3.0, 4.0}},
      {"billet", "cases/billet.toml", {"time.end=0.1"}, {0.05, 0.1}},
      {"weiner_boley_2d_implicit", "cases/weiner_boley_2d_implicit.toml", {"time.end=0.5"}, {0.25, 0.5}},
      {"weiner_boley_3d_implicit", "cases/weiner_boley_3d_implicit.toml", {"time.end=0.5"}, {0.25, 0.5}},
  };
}

std::vector<Row> fingerprint(const ShortRun& run, const std::filesystem::path& source_dir) {
  std::vector<std::string> overrides = run.overrides;
  overrides.push_back(fmt::format("output.times=[{:.17g}]", fmt::join(run.times, ",")));
  const Case c = load_case(source_dir / run.deck, overrides);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  std::vector<Row> rows;
  for (double t : run.times) {
    while (sim.time() < t * (1.0 - 1e-14)) sim.step(t);
    const Model& m = sim.model();
    const EnergyAudit& e = sim.energy();
    Row r;
    auto add = [&](const char* name, double value) {
      r.names.emplace_back(name);
      r.values.push_back(value);
    };
    add("time", sim.time());
    add("steps", static_cast<double>(sim.steps()));
    add("nominal_dt", sim.nominal_dt());
    add("kinetic_J", e.kinetic);
    add("strain_J", e.strain);
    add("hourglass_J", e.hourglass);
    add("plastic_work_J", e.plastic_work);
    add("boundary_heat_J", e.boundary_heat);
    add("stored_enthalpy_change_J", e.stored_enthalpy_change);
    add("added_mass_ratio", e.added_mass_ratio);
    const Norms T = norms_of(m.T), u = norms_of(m.u), s = norms_of(cell_stress(m));
    add("temperature_l2", T.l2);
    add("temperature_max", T.max_abs);
    add("displacement_l2", u.l2);
    add("displacement_max", u.max_abs);
    add("stress_l2", s.l2);
    add("stress_max", s.max_abs);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string to_csv(const std::vector<Row>& rows) {
  std::string out;
  if (rows.empty()) return out;
  out += fmt::format("{}\n", fmt::join(rows[0].names, ","));
  for (const Row& r : rows) out += fmt::format("{:.17g}\n", fmt::join(r.values, ","));
  return out;
}

std::vector<Row> from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> names;
  std::vector<Row> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream s(l);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    return f;
  };
  if (!std::getline(in, line)) return rows;
  names = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    Row r;
    r.names = names;
    for (const std::string& f : split(line)) r.values.push_back(std::stod(f));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace meniscus::fingerprint
