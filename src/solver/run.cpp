// SPDX-License-Identifier: MIT
// The run around the step: output times hit exactly, HDF5/XDMF and probe output, progress lines, checkpoints,
// SIGINT, the last good state on numerical failure, and summary.json.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "meniscus/core/error.hpp"
#include "meniscus/io/durable_file.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/io/results_writer.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/solver/shell_fronts.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/progress.hpp"
#include "meniscus/solver/run_folder.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

volatile std::sig_atomic_t interrupt_requested = 0;
extern "C" void on_sigint(int) { interrupt_requested = 1; }

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// Output times: the listed ones, every `interval`, and the end; sorted, unique, within (0, end].
std::vector<double> output_times(const OutputConfig& out, double end) {
  std::vector<double> t;
  for (double x : out.times)
    if (x > 0.0 && x <= end) t.push_back(x);
  if (out.interval > 0.0)
    for (long k = 1; k * out.interval < end * (1.0 - 1e-12); ++k) t.push_back(static_cast<double>(k) * out.interval);
  t.push_back(end);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), [end](double a, double b) { return std::abs(a - b) <= 1e-12 * end; }),
          t.end());
  return t;
}

/// JSON string literals, comma-separated: "a", "b \"c\"".
std::string quoted_list(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    out += out.empty() ? "\n    \"" : ",\n    \"";
    for (char c : item) {
      if (c == '"' || c == '\\') out += '\\';
      if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
    out += '"';
  }
  return out.empty() ? out : out + "\n  ";
}

}  // namespace

std::string RunSummary::to_json() const {
  const auto peak = [](const AuditPeak& p, double limit) {
    return fmt::format("{{ \"peak\": {:.6g}, \"time\": {:.9g}, \"step\": {}, \"limit\": {:.6g} }}", p.value, p.time,
                       p.step, limit);
  };
  return fmt::format(
      "{{\n"
      "  \"status\": \"{}\",\n"
      "  \"run_id\": \"{}\",\n"
      "  \"method\": \"{}\",\n{}"
      "  \"steps\": {},\n  \"thermal_substeps\": {},\n  \"end_time\": {:.17g},\n  \"wall_s\": {:.6g},\n"
      "  \"elements\": {},\n  \"nodes\": {},\n  \"dofs\": {},\n  \"ranks\": {},\n"
      "  \"ns_per_element_step\": {:.6g},\n  \"peak_rss_mb\": {:.6g},\n"
      "  \"max_kinetic_to_strain_energy_ratio\": {:.6g},\n  \"max_added_mass_ratio\": {:.6g},\n"
      "  \"audit\": {{\n    \"within_limits\": {},\n    \"criterion\": \"{}\",\n"
      "    \"kinetic_to_strain_energy_ratio\": {},\n    \"added_mass_ratio\": {}\n  }},\n"
      "  \"energy\": {{\n    \"kinetic_J\": {:.9g},\n    \"strain_J\": {:.9g},\n    \"hourglass_J\": {:.9g},\n"
      "    \"plastic_work_J\": {:.9g},\n    \"boundary_heat_J\": {:.9g},\n    \"stored_enthalpy_change_J\": {:.9g}\n  }},\n"
      "  \"warnings\": [{}]\n"
      "}}\n",
      status, run_id, method,
      method == "implicit"
          ? fmt::format("  \"newton_iterations\": {},\n  \"heat_iterations\": {},\n  \"attempts\": {},\n"
                        "  \"cutbacks\": {},\n  \"rejected_iterations\": {},\n",
                        newton_iterations, heat_iterations, attempts, cutbacks, rejected_iterations)
          : std::string(),
      steps, thermal_substeps, end_time, wall_s, elements, nodes, dofs, ranks, ns_per_element_step,
      peak_rss_mb, energy.ke_se.value, energy.added_mass.value, audit == AuditVerdict::within ? "true" : "false",
      to_string(audit), peak(energy.ke_se, ke_se_limit), peak(energy.added_mass, added_mass_limit), energy.kinetic,
      energy.strain, energy.hourglass, energy.plastic_work, energy.boundary_heat, energy.stored_enthalpy_change,
      quoted_list(warnings));
}

RunSummary Simulation::run(const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const bool root = comm_.is_root();
  const TimeControl& tc = deck_.time;
  initialize();
  const bool restarting = !opt.restart_dir.empty();
  // A restart in its own folder continues that folder's results.h5 and probe files (run_folder.hpp).
  const bool continuing = restarting && !opt.output_dir.empty() && std::filesystem::exists(opt.output_dir) &&
                          std::filesystem::equivalent(opt.restart_dir, opt.output_dir);
  if (restarting) {
    const std::filesystem::path checkpoint = opt.restart_dir / "checkpoint.bin";
    read_checkpoint(checkpoint);  // refuses another mesh or model, naming what differs
    check_restart(opt.restart_dir, run_id_, time_, deck_, opt.stop_time);  // stale, or nothing left to run
  } else {
    check_before_first_step();  // probes and a fixed step, before any file exists
    run_id_ = comm_.broadcast_from_lowest(comm_.is_root(), comm_.is_root() ? new_run_id() : std::string());
  }
  // Partition weights from the state: a restart repartitions at once, a rebalance interval every so often
  // (both only when partitioned, with an output directory to move the state through).
  const ParallelConfig& pc = deck_.parallel;
  const bool can_rebalance = comm_.size() > 1 && !opt.output_dir.empty();
  const std::filesystem::path rebalance_file = opt.output_dir / "rebalance.bin";
  auto rebalance_now = [&]() {
    const double before = load_imbalance();
    rebalance(rebalance_file);
    const double after = load_imbalance();
    if (opt.progress && root)
      std::printf("  t %-10.5g s  repartitioned: load imbalance (largest rank / mean, solid cells weighing %g) "
                  "%.3f -> %.3f\n", time_, pc.solid_cell_weight, before, after);
  };
  if (!opt.restart_dir.empty() && can_rebalance && pc.solid_cell_weight != 1.0) {
    if (root) std::filesystem::create_directories(opt.output_dir);
    rebalance_now();
  }
  if (pc.rebalance_interval > 0.0 && comm_.size() > 1 && opt.output_dir.empty() && root)
    std::fprintf(stderr, "meniscus: warning: parallel.rebalance_interval needs an output directory; not rebalancing\n");
  double next_rebalance =
      pc.rebalance_interval > 0.0 && can_rebalance ? (std::floor(time_ / pc.rebalance_interval) + 1.0) * pc.rebalance_interval : unlimited;
  const double end = opt.stop_time > 0.0 ? std::min(opt.stop_time, tc.end_time) : tc.end_time;
  const bool stopping_early = opt.stop_time > 0.0 && opt.stop_time < tc.end_time;
  // A stop time ends the run at the first step boundary past it (never by shortening a step), so that a
  // restart from its checkpoint repeats the uninterrupted step sequence bit for bit.
  const std::vector<double> outs = output_times(deck_.output, tc.end_time);
  std::size_t next_out = 0;
  while (next_out < outs.size() && outs[next_out] <= time_ * (1.0 + 1e-12)) ++next_out;

  std::optional<ResultsWriter> writer;
  std::optional<LineProbes> probes;
  std::optional<ShellFronts> fronts;
  int output_index = 0;
  if (!opt.output_dir.empty()) {
    if (!deck_.output.probes.empty()) {
      probes.emplace(mesh_, deck_.output.probes);
      fronts.emplace(*probes, mesh_, deck_);
    }
    // Each rank writes its block of rows of the global mesh and of every field (no gather to rank 0).
    plan_output();
    const RowBlock n = output_rows_.node_block(), c = output_rows_.cell_block();
    writer.emplace(opt.output_dir, mesh_, comm_,
                   OutputPartition{{n.first, n.count}, {c.first, c.count}, {}, /*mesh_is_global=*/true},
                   continuing ? time_ : -1.0);
    output_index = writer->num_steps();
    if (root) {
      trim_probe_files(opt.output_dir, output_index, time_);  // a reused folder, or the steps after a restart
      write_resolved_deck(deck_, opt.output_dir);
      write_running_summary(opt.output_dir, run_id_);
    }
  }
  OutputFields fields;
  double last_output_time = -1.0;
  auto write_output = [&]() {
    if (!writer) return;
    fields.collect(*this, deck_.output, probes.has_value());
    writer->write_step(time_, fields.nodes, fields.cells);
    if (probes) {
      // The fronts need the whole temperature on rank 0: the probes' copy, or a gather (collective) of its own.
      std::vector<double> whole_t;
      if (!deck_.output.wants("temperature")) whole_t = gather_node_field(comm_, dist_, mesh_, model_.T, 1);
      write_on_root(comm_, [&] {  // rank 0 writes; all learn whether it could (no rank left waiting for one that gave up)
        probes->write(opt.output_dir, output_index, time_, fields.probe_nodes, fields.probe_cells);
        FieldView t{"temperature", 1, whole_t};
        for (const FieldView& f : fields.probe_nodes)
          if (f.name == "temperature") t = f;
        fronts->write(opt.output_dir, time_, t);
      });
    }
    last_output_time = time_;
    ++output_index;
  };
  if (!restarting) write_output();  // the initial state: every run's results start at t = 0
  // "The last good state" for a failure, refreshed every 100 steps: only the fields the output reads change
  // during a run (geometry and boundary data do not), so only those are copied.
  struct Snapshot {
    std::vector<double> u, v, T;
    std::vector<std::vector<double>> stress, density;
    std::vector<BlockMaterial> material;
    void swap_with(Model& m) {
      u.swap(m.u), v.swap(m.v), T.swap(m.T);
      for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        stress[b].swap(m.blocks[b].stress);
        density[b].swap(m.blocks[b].scaled_density);
        std::swap(material[b], m.blocks[b].material);
      }
    }
  } snapshot;
  double snapshot_time = time_;
  bool have_snapshot = false, take_snapshot = true;

  interrupt_requested = 0;
  auto previous_handler = std::signal(SIGINT, on_sigint);
  RunSummary sum;
  const auto wall0 = clock::now();
  auto last_progress = wall0;
  const long steps0 = steps_;
  long last_progress_steps = steps_;
  double next_checkpoint = tc.checkpoint_every > 0.0 ? (std::floor(time_ / tc.checkpoint_every) + 1.0) * tc.checkpoint_every : unlimited;
  auto fill = [&](double wall) {
    sum.steps = steps_;
    sum.thermal_substeps = thermal_substeps_;
    sum.end_time = time_;
    sum.wall_s = wall;
    sum.elements = mesh_.num_cells();
    sum.nodes = mesh_.num_nodes();
    sum.dofs = sum.nodes * (model_.dim + 1) + (model_.out_of_plane.active ? 1 : 0);
    sum.ranks = comm_.size();
    const long run_steps = steps_ - steps0;
    sum.ns_per_element_step = run_steps > 0 ? wall * 1e9 / (static_cast<double>(run_steps) * sum.elements) : 0.0;
    sum.peak_rss_mb = comm_.max(peak_rss_mb());  // per rank: the largest
    sum.energy = energy_;
    sum.ke_se_limit = tc.energy_ratio_warning;
    sum.added_mass_limit = tc.added_mass_limit;
    sum.audit = judge(energy_, tc.energy_ratio_warning, tc.added_mass_limit);
    if (implicit_) {
      const ImplicitCounters& k = implicit_->state.counters;
      sum.method = "implicit";
      sum.newton_iterations = k.newton_iterations, sum.heat_iterations = k.heat_iterations;
      sum.attempts = k.attempts, sum.cutbacks = k.cutbacks, sum.rejected_iterations = k.rejected_iterations;
    }
    sum.run_id = run_id_;
    sum.warnings = opt.warnings;
  };
  try {
    while (next_out < outs.size() && (stopping_early ? time_ < end : time_ < end * (1.0 - 1e-14))) {
      if (interrupt_requested) {
        sum.interrupted = true;
        sum.status = "interrupted";
        break;
      }
      // An implicit step that fails leaves the model at its start: the snapshot of every step is the last good one.
      if (take_snapshot || steps_ % 100 == 0 || implicit_) {
        take_snapshot = false;
        // Vector assignment reuses the storage after the first copy: no allocation in later passes.
        snapshot.u = model_.u, snapshot.v = model_.v, snapshot.T = model_.T;
        snapshot.stress.resize(model_.blocks.size());
        snapshot.density.resize(model_.blocks.size());
        snapshot.material.resize(model_.blocks.size(), model_.blocks.front().material);
        for (std::size_t b = 0; b < model_.blocks.size(); ++b) {
          snapshot.stress[b] = model_.blocks[b].stress;
          snapshot.density[b] = model_.blocks[b].scaled_density;
          snapshot.material[b] = model_.blocks[b].material;
        }
        snapshot_time = time_;
        have_snapshot = true;
      }
      step(outs[next_out]);
      if (time_ >= outs[next_out] * (1.0 - 1e-14)) {
        write_output();
        ++next_out;
      }
      if (time_ >= next_rebalance && time_ < end * (1.0 - 1e-14)) {
        rebalance_now();
        if (writer) plan_output();
        take_snapshot = true;  // the snapshot holds the old partition's arrays
        while (next_rebalance <= time_) next_rebalance += pc.rebalance_interval;
      }
      if (time_ >= next_checkpoint && !opt.output_dir.empty()) {
        write_checkpoint(opt.output_dir / "checkpoint.bin");
        next_checkpoint += tc.checkpoint_every;
      }
      if (opt.progress && root && (steps_ & 63) == 0) {
        const auto now = clock::now();
        const double since = std::chrono::duration<double>(now - last_progress).count();
        if (since >= tc.progress_interval) {
          // Time to go: the steps left at the step schedule, at the wall time per step since the last line.
          const double per_step = steps_ > last_progress_steps ? since / static_cast<double>(steps_ - last_progress_steps) : 0.0;
          const double eta = remaining_steps(tc, time_, end, dt_nominal_) * per_step;
          last_progress = now;
          last_progress_steps = steps_;
          // Heat audit: stored enthalpy change against the heat that entered, relative to the larger.
          const double heat = std::max(std::abs(energy_.boundary_heat), std::abs(energy_.stored_enthalpy_change));
          const double heat_error = heat > 0 ? (energy_.stored_enthalpy_change - energy_.boundary_heat) / heat : 0.0;
          std::printf("  t %-10.5g s (%5.1f%%)  step %-9ld dt %.3e s [%s%s%s]  KE/SE %.2e  added mass %.3g  heat "
                      "balance %.1e  ETA %.0f s\n",
                      time_, 100.0 * time_ / end, steps_, dt_prev_, to_string(control_), tc.auto_step ? ", auto: " : "",
                      tc.auto_step ? to_string(auto_reason_) : "", energy_.ke_se_ratio, energy_.added_mass_ratio,
                      heat_error, eta);
          std::fflush(stdout);
        }
      }
    }
  } catch (const NumericalError& e) {
    std::signal(SIGINT, previous_handler);
    fill(std::chrono::duration<double>(clock::now() - wall0).count());
    if (writer && have_snapshot) {
      snapshot.swap_with(model_);
      const double t_fail = time_;
      time_ = snapshot_time;
      if (snapshot_time != last_output_time) write_output();
      writer->close();
      time_ = t_fail;
      snapshot.swap_with(model_);
      sum.status = std::string("failed: ") + e.what();
      if (root) {
        write_file_atomically(opt.output_dir / "summary.json", sum.to_json());
        std::fprintf(stderr, "meniscus: wrote the last good state (t = %.9g s) to %s\n", snapshot_time,
                     (opt.output_dir / "results.h5").c_str());
      }
    }
    throw;
  }
  std::signal(SIGINT, previous_handler);
  // A run that reached its end closes its last, partial audit window (a stopped one leaves it open for the
  // restart, which then audits the steps an uninterrupted run would).
  if (!sum.interrupted && !stopping_early && energy_.window_steps > 0) close_audit_window();
  fill(std::chrono::duration<double>(clock::now() - wall0).count());
  // An interrupted or stopped run ends with a frame of the state it stops in (the one its checkpoint holds).
  if ((sum.interrupted || stopping_early) && time_ != last_output_time) write_output();
  if (!sum.interrupted && stopping_early) sum.status = "stopped";  // at --stop-time, with a checkpoint
  if (sum.status == "completed" && sum.audit != AuditVerdict::within) {
    // Outside a limit the results are not the quasi-static solution the run claims: never "completed".
    const AuditPeak& p = sum.audit == AuditVerdict::kinetic_energy ? energy_.ke_se : energy_.added_mass;
    const double limit = sum.audit == AuditVerdict::kinetic_energy ? tc.energy_ratio_warning : tc.added_mass_limit;
    const std::string what = fmt::format("{} {:.3g} above its limit {:.3g} at t = {:.6g} s (step {})",
                                         to_string(sum.audit), p.value, limit, p.time, p.step);
    sum.status = (tc.audit_fails_run ? "audit failed: " : "completed outside the audit's limits: ") + what;
    if (root)
      std::fprintf(stderr, "meniscus: %s: %s; inertia or added mass alters these results: lower time.target_dt "
                   "or use target_dt = \"auto\"\n", tc.audit_fails_run ? "error" : "warning", what.c_str());
  }
  if (!opt.output_dir.empty() && (sum.interrupted || opt.stop_time > 0.0 || tc.checkpoint_every > 0.0))
    write_checkpoint(opt.output_dir / "checkpoint.bin");
  if (writer) writer->close();

  if (root && !opt.output_dir.empty()) write_file_atomically(opt.output_dir / "summary.json", sum.to_json());
  return sum;
}

}  // namespace meniscus
