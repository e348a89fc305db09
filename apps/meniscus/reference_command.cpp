// SPDX-License-Identifier: MIT
// `meniscus reference weiner-boley --time T [-o file.csv] [--points N] [--depth D]`: writes the Weiner–Boley
// semi-analytical solution (docs/verification.md) at time T as CSV columns x (mm), T (°C), σy (MPa), to stdout
// or to a file, for plotting against FE results.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "meniscus/verification/csv.hpp"
#include "meniscus/verification/weiner_boley.hpp"

namespace meniscus::cli {
namespace {

struct WeinerBoleyOptions {
  double time = 0.0;       ///< s
  std::string output;      ///< CSV path; empty: stdout
  int points = 301;        ///< samples on [0, depth]
  double depth_mm = 30.0;  ///< sampled depth from the chill face, mm (the FE plate thickness)
};

int write_weiner_boley(const WeinerBoleyOptions& o) {
  const WeinerBoley reference;
  const WeinerBoleyProfile profile = reference.sample_profile(o.time, o.depth_mm * 1e-3, o.points);
  std::vector<double> x_mm(profile.x.size()), stress_mpa(profile.stress.size());
  for (std::size_t i = 0; i < profile.x.size(); ++i) {
    x_mm[i] = profile.x[i] * 1e3;
    stress_mpa[i] = profile.stress[i] * 1e-6;
  }
  const CsvColumn columns[] = {{"x_mm", x_mm}, {"temperature_C", profile.temperature}, {"stress_y_MPa", stress_mpa}};
  if (o.output.empty()) {
    write_csv(std::cout, columns);
  } else {
    write_csv_file(o.output, columns);
    std::cerr << fmt::format("meniscus: Weiner-Boley at t = {} s: front {:.4f} mm, surface stress {:.3f} MPa, "
                             "peak tension {:.3f} MPa at {:.4f} mm -> {}\n",
                             o.time, reference.front_position(o.time) * 1e3, reference.surface_stress(o.time) * 1e-6,
                             reference.peak_tension() * 1e-6, reference.peak_tension_position(o.time) * 1e3, o.output);
  }
  return 0;
}

}  // namespace

void add_reference_command(CLI::App& app, Action& action) {
  CLI::App* reference = app.add_subcommand("reference", "Write a semi-analytical reference solution as CSV");
  reference->require_subcommand(1);

  auto options = std::make_shared<WeinerBoleyOptions>();
  CLI::App* wb = reference->add_subcommand(
      "weiner-boley", "Weiner & Boley (1963) solidifying plate, Table I of Koric et al. (2009): x mm, T C, sy MPa");
  wb->add_option("--time", options->time, "Time since the chill, s")->required()->check(CLI::PositiveNumber);
  wb->add_option("-o,--output", options->output, "CSV file to write (default: standard output)");
  wb->add_option("--points", options->points, "Number of equally spaced samples")
      ->check(CLI::Range(2, 10000000))
      ->capture_default_str();
  wb->add_option("--depth", options->depth_mm, "Sampled depth from the chill face, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  wb->callback([options, &action] { action = [options] { return write_weiner_boley(*options); }; });
}

}  // namespace meniscus::cli
