// SPDX-License-Identifier: MIT
// `meniscus material-point`: one material point under a prescribed strain and temperature history, as CSV.
//
//   meniscus material-point --steel --carbon 0.27 --temperature 1300 --strain-rate 1e-4 --target-strain 0.01
//   meniscus material-point --deck case.toml --material shell --temperature-history 0:1500,17:1100
//       --target-strain 0.01,-0.01 --stress-state biaxial --dt 0.01 --output point.csv      (one line)
// The driver logic lives in the library (meniscus/material/point_driver.hpp); this file only maps options.
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/material/point_driver.hpp"
#include "meniscus/material/steel_properties.hpp"

namespace meniscus::cli {
namespace {

struct MaterialPointOptions {
  std::string deck;
  std::string material;
  std::vector<std::string> overrides;
  bool steel = false;
  std::string grade = "paper_0.27C";
  std::optional<double> carbon, liquidus, solidus;
  std::optional<double> temperature;
  std::string temperature_history;  // "t0:T0,t1:T1,..."
  double strain_rate = 1e-4;
  std::vector<double> targets{0.01};
  std::string stress_state = "uniaxial";
  double dt = 0.1;
  std::string output;
};

/// "0:1500,17:1100" → a table T(t). Times strictly increasing.
Table1D parse_temperature_history(const std::string& text) {
  std::vector<double> t, y;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no ':'");
      t.push_back(std::stod(item.substr(0, colon)));
      y.push_back(std::stod(item.substr(colon + 1)));
    } catch (const std::exception&) {
      throw InputError("--temperature-history: expected TIME:TEMPERATURE pairs separated by commas, got '" + item + "'");
    }
  }
  try {
    return Table1D(std::move(t), std::move(y));
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--temperature-history: ") + e.what());
  }
}

MaterialConfig material_from_options(const MaterialPointOptions& o) {
  if (o.steel == !o.deck.empty())
    throw InputError("material-point: give either --steel or --deck FILE --material NAME");
  if (!o.deck.empty()) {
    if (o.material.empty()) throw InputError("material-point: --deck needs --material NAME");
    const Deck deck = parse_deck(o.deck, o.overrides);
    const MaterialConfig* m = deck.find_material(o.material);
    if (!m) throw InputError(fmt::format("{}: no material named '{}'", o.deck, o.material));
    return *m;
  }
  MaterialConfig m;
  m.name = "steel";
  if (!apply_steel_grade(o.grade, m)) throw InputError("material-point: unknown steel grade '" + o.grade + "'");
  if (o.carbon) m.steel.carbon = *o.carbon;
  if (o.liquidus) m.thermal.liquidus = *o.liquidus;
  if (o.solidus) m.thermal.solidus = *o.solidus;
  if (o.carbon && (!o.liquidus || !o.solidus) && *o.carbon != 0.27)
    std::fprintf(stderr, "meniscus: warning: --carbon %g with the %s liquidus/solidus (%.2f/%.2f °C); give "
                 "--liquidus and --solidus for another grade\n", *o.carbon, o.grade.c_str(), m.thermal.liquidus,
                 m.thermal.solidus);
  return m;
}

int run_material_point_command(const MaterialPointOptions& o) {
  const MaterialConfig m = material_from_options(o);
  PointHistory h;
  if (o.stress_state == "uniaxial") {
    h.mode = StressState::uniaxial;
  } else if (o.stress_state == "biaxial" || o.stress_state == "equal_biaxial") {
    h.mode = StressState::equal_biaxial;
  } else {
    throw InputError("--stress-state: expected uniaxial or biaxial, got '" + o.stress_state + "'");
  }
  if (o.temperature && !o.temperature_history.empty())
    throw InputError("material-point: give --temperature or --temperature-history, not both");
  if (!o.temperature && o.temperature_history.empty())
    throw InputError("material-point: give --temperature T or --temperature-history t0:T0,t1:T1,...");
  h.temperature = o.temperature ? Table1D(*o.temperature) : parse_temperature_history(o.temperature_history);
  h.strain_rate = o.strain_rate;
  h.dt = o.dt;
  h.target_strains = o.targets;

  const PointRun run = run_material_point(m, h);

  std::ofstream file;
  if (!o.output.empty()) {
    file.open(o.output);
    if (!file) throw InputError("--output: cannot write '" + o.output + "'");
  }
  std::ostream& out = o.output.empty() ? std::cout : file;
  out << "time_s,total_strain,stress_MPa,inelastic_strain,equivalent_inelastic_strain,temperature_C,active_law\n";
  for (const PointRecord& r : run.records)
    out << fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{}\n", r.time, r.strain, r.stress * 1e-6,
                       r.inelastic_strain, r.equivalent_strain, r.temperature, active_law_name(r.law));
  out.flush();
  if (!run.converged) throw NumericalError(run.failure);
  return 0;
}

}  // namespace

void add_material_point_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<MaterialPointOptions>();
  CLI::App* sub = app.add_subcommand("material-point", "Run one material point under a prescribed history (CSV)");
  sub->add_option("--deck", o->deck, "Deck (TOML) holding the material");
  sub->add_option("--material", o->material, "Name of the [material.NAME] table in the deck");
  sub->add_option("--set", o->overrides, "Deck override key=value (repeatable)");
  sub->add_flag("--steel", o->steel, "Use the built-in plain-carbon steel");
  sub->add_option("--grade", o->grade, "Steel grade preset")->capture_default_str();
  sub->add_option("--carbon", o->carbon, "Steel carbon content, wt%");
  sub->add_option("--liquidus", o->liquidus, "Steel liquidus, °C");
  sub->add_option("--solidus", o->solidus, "Steel solidus, °C");
  sub->add_option("--temperature", o->temperature, "Constant temperature, °C");
  sub->add_option("--temperature-history", o->temperature_history, "Temperature history t0:T0,t1:T1,... (s:°C)");
  sub->add_option("--strain-rate", o->strain_rate, "Axial strain rate magnitude, 1/s")->capture_default_str();
  sub->add_option("--target-strain", o->targets, "Axial strain target(s), visited in order, e.g. 0.01,-0.01")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--stress-state", o->stress_state, "uniaxial or biaxial (equal-biaxial)")->capture_default_str();
  sub->add_option("--dt", o->dt, "Step size, s")->capture_default_str();
  sub->add_option("--output,-o", o->output, "CSV file (default: standard output)");
  sub->callback([o, &action] { action = [o] { return run_material_point_command(*o); }; });
}

}  // namespace meniscus::cli
