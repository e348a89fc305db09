// SPDX-License-Identifier: MIT
// `meniscus run DECK -o DIR` and `meniscus check DECK`. Both make the same set-up checks (load_case: deck, mesh,
// physical sanity; the output folder; Simulation::check_before_first_step: probes, a fixed step), so that
// `check` passing means `run` starts. The console gets progress lines on stdout and the set-up notes and
// warnings on stderr; the resolved deck goes to DIR/deck.resolved.toml.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/io/output_directory.hpp"
#include "meniscus/parallel/communicator.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus::cli {
namespace {

struct RunArgs {
  std::string deck;
  std::string output;
  std::string restart;
  std::vector<std::string> overrides;
  double stop_time = -1.0;
  double checkpoint_every = -1.0;
  bool quiet = false;
};

std::filesystem::path output_dir_of(const RunArgs& a) {
  return a.output.empty() ? std::filesystem::path("results") / std::filesystem::path(a.deck).stem()
                          : std::filesystem::path(a.output);
}

/// The set-up notes and warnings (input/sanity_checks.hpp), on stderr from rank 0.
void print_setup_messages(const Deck& deck, const Communicator& comm) {
  if (!comm.is_root()) return;
  for (const std::string& n : deck.notes) std::fprintf(stderr, "meniscus: note: %s\n", n.c_str());
  for (const std::string& w : deck.warnings) std::fprintf(stderr, "meniscus: warning: %s\n", w.c_str());
}

}  // namespace

void add_run_commands(CLI::App& app, Action& action) {
  static RunArgs run_args, check_args;

  CLI::App* run = app.add_subcommand("run", "Run a case: meniscus run DECK -o DIR");
  run->add_option("deck", run_args.deck, "input deck (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", run_args.output, "output folder (default results/<deck name>)");
  run->add_option("--set", run_args.overrides, "override a deck value: --set time.end=5 (repeatable)");
  run->add_option("--restart", run_args.restart,
                  "continue from DIR/checkpoint.bin (with -o DIR: in the same results files)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--stop-time", run_args.stop_time, "stop (and checkpoint) at this simulated time, s");
  run->add_option("--checkpoint-every", run_args.checkpoint_every, "checkpoint interval in simulated time, s");
  run->add_flag("-q,--quiet", run_args.quiet, "no progress lines");
  run->callback([&action]() {
    action = []() {
      const Communicator comm = Communicator::world();
      std::vector<std::string> ov = run_args.overrides;
      if (run_args.checkpoint_every >= 0) ov.push_back("time.checkpoint_every=" + std::to_string(run_args.checkpoint_every));
      const Case c = load_case(run_args.deck, ov);
      RunOptions opt;
      opt.output_dir = output_dir_of(run_args);
      check_output_directory(opt.output_dir, "-o " + opt.output_dir.string());
      opt.restart_dir = run_args.restart;
      opt.progress = !run_args.quiet;
      opt.stop_time = run_args.stop_time;
      opt.warnings = c.deck.warnings;
      print_setup_messages(c.deck, comm);
      Simulation sim(c.deck, c.mesh, comm);
      const RunSummary s = sim.run(opt);
      if (comm.is_root()) {
        std::printf(
            "meniscus: %s at t = %.6g s after %ld steps in %.3f s wall: %d cells, %.1f ns per element-step, "
            "max KE/SE %.3g, max added-mass ratio %.3g, peak RSS %.0f MB\n  results in %s\n",
            s.status.c_str(), s.end_time, s.steps, s.wall_s, s.elements, s.ns_per_element_step,
            s.energy.ke_se.value, s.energy.added_mass.value, s.peak_rss_mb, opt.output_dir.c_str());
      }
      if (s.interrupted) return 130;
      return s.audit != AuditVerdict::within && c.deck.time.audit_fails_run ? exit_audit_failure : 0;
    };
  });

  CLI::App* check = app.add_subcommand("check", "Make every check a run makes before its first step; write nothing");
  check->add_option("deck", check_args.deck, "input deck (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("-o,--output", check_args.output, "the output folder to check (default results/<deck name>)");
  check->add_option("--set", check_args.overrides, "override a deck value (repeatable)");
  check->callback([&action]() {
    action = []() {
      const Communicator comm = Communicator::world();
      const Case c = load_case(check_args.deck, check_args.overrides);
      const std::filesystem::path dir = output_dir_of(check_args);
      check_output_directory(dir, "-o " + dir.string());
      print_setup_messages(c.deck, comm);
      Simulation sim(c.deck, c.mesh, comm);
      sim.initialize();
      sim.check_before_first_step();
      if (comm.is_root())
        std::printf("meniscus: %s is valid (%d nodes, %d cells)%s\n", check_args.deck.c_str(), c.mesh.num_nodes(),
                    c.mesh.num_cells(),
                    c.deck.warnings.empty() ? "" : fmt::format(", with {} warning{}", c.deck.warnings.size(),
                                                               c.deck.warnings.size() == 1 ? "" : "s").c_str());
      return 0;
    };
  });
}

}  // namespace meniscus::cli
