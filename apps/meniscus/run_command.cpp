// SPDX-License-Identifier: MIT
// `meniscus run DECK -o DIR` and `meniscus check DECK`.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"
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

}  // namespace

void add_run_commands(CLI::App& app, Action& action) {
  static RunArgs run_args, check_args;

  CLI::App* run = app.add_subcommand("run", "Run a case: meniscus run DECK -o DIR");
  run->add_option("deck", run_args.deck, "input deck (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", run_args.output, "output folder (default results/<deck name>)");
  run->add_option("--set", run_args.overrides, "override a deck value: --set time.end=5 (repeatable)");
  run->add_option("--restart", run_args.restart, "continue from DIR/checkpoint.bin")->check(CLI::ExistingDirectory);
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
      opt.output_dir = run_args.output.empty()
                           ? std::filesystem::path("results") / std::filesystem::path(run_args.deck).stem()
                           : std::filesystem::path(run_args.output);
      opt.restart_dir = run_args.restart;
      if (!opt.restart_dir.empty() && std::filesystem::exists(opt.output_dir) &&
          std::filesystem::equivalent(opt.restart_dir, opt.output_dir))
        throw InputError("--restart " + run_args.restart + ": write the restarted run to a new folder (-o); its " +
                         "results.h5 starts at the restart time and would replace the earlier steps");
      prepare_output_directory(opt.output_dir, comm);  // before any work: a folder we cannot write is bad input
      opt.progress = !run_args.quiet;
      opt.stop_time = run_args.stop_time;
      if (comm.is_root() && !run_args.quiet) std::printf("%s\n", describe_deck(c.deck).c_str());
      Simulation sim(c.deck, c.mesh, comm);
      const RunSummary s = sim.run(opt);
      if (comm.is_root()) {
        std::printf(
            "meniscus: %s at t = %.6g s after %ld steps in %.3f s wall: %d cells, %.1f ns per element-step, "
            "max KE/SE %.3g, max added-mass ratio %.3g, peak RSS %.0f MB\n  results in %s\n",
            s.status.c_str(), s.end_time, s.steps, s.wall_s, s.elements, s.ns_per_element_step,
            s.energy.max_ke_se_ratio, s.energy.max_added_mass_ratio, s.peak_rss_mb, opt.output_dir.c_str());
      }
      return s.interrupted ? 130 : 0;
    };
  });

  CLI::App* check = app.add_subcommand("check", "Validate a deck and its mesh; write nothing");
  check->add_option("deck", check_args.deck, "input deck (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", check_args.overrides, "override a deck value (repeatable)");
  check->callback([&action]() {
    action = []() {
      const Case c = load_case(check_args.deck, check_args.overrides);
      std::printf("%s\nmeniscus: %s is valid (%d nodes, %d cells)\n", describe_deck(c.deck).c_str(),
                  check_args.deck.c_str(), c.mesh.num_nodes(), c.mesh.num_cells());
      return 0;
    };
  });
}

}  // namespace meniscus::cli
