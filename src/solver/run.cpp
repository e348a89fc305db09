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

#include <fmt/format.h>

#include "meniscus/core/error.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/io/results_writer.hpp"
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

bool wants(const OutputConfig& out, std::string_view name) {
  return std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end();
}

/// The fields of one output, owned here so that the views stay valid while written. Each rank keeps its block
/// of every field (Simulation::output_*_field) and writes it as its slab of results.h5. Probes sample whole
/// fields on rank 0, so with probes every field is also gathered there (probe_nodes / probe_cells).
struct OutputFields {
  struct Field {
    const char* name;
    int components;
    bool on_cells;
    std::vector<double> block, whole;  ///< this rank's block; the whole field on rank 0 (probes only)
  };
  std::vector<Field> fields;
  std::vector<FieldView> nodes, cells, probe_nodes, probe_cells;

  void collect(const Simulation& sim, const OutputConfig& out, bool for_probes) {
    const Model& m = sim.model();
    fields.clear();
    auto add = [&](const char* name, const std::vector<double>& local, int comps, bool on_cells) {
      Field f{name, comps, on_cells, {}, {}};
      f.block = on_cells ? sim.output_cell_field(local, comps) : sim.output_node_field(local, comps);
      if (for_probes)
        f.whole = on_cells ? sim.gather_cell_field(local, comps) : sim.gather_node_field(local, comps);
      fields.push_back(std::move(f));
    };
    if (wants(out, "temperature")) add("temperature", m.T, 1, false);
    if (wants(out, "displacement")) add("displacement", m.u, 3, false);
    if (wants(out, "velocity")) add("velocity", m.v, 3, false);
    if (wants(out, "stress")) add("stress", sim.cell_stress(), 6, true);
    std::vector<double> e, l;
    gather_point_outputs(m, e, l);
    if (wants(out, "equivalent_plastic_strain")) add("equivalent_plastic_strain", e, 1, true);
    if (wants(out, "active_law")) add("active_law", l, 1, true);
    if (wants(out, "liquid_fraction")) add("liquid_fraction", sim.cell_liquid_fraction(), 1, true);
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
    if (wants(out, "gap_conductance") || wants(out, "mold_normal")) {
      std::vector<double> h(m.num_nodes, 0.0), n(static_cast<std::size_t>(m.num_nodes) * 3, 0.0);
      for (const MoldContact& c : sim.contacts()) {
        const std::vector<double> hc = c.heat_transfer_coefficients(m, sim.time());
        for (std::size_t k = 0; k < c.nodes().size(); ++k) {
          h[c.nodes()[k]] = hc[k];
          for (int d = 0; d < 2; ++d) n[static_cast<std::size_t>(c.nodes()[k]) * 3 + d] = c.normals()[k * 2 + d];
        }
      }
      if (wants(out, "gap_conductance")) add("gap_conductance", h, 1, false);
      if (wants(out, "mold_normal")) add("mold_normal", n, 3, false);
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
};

}  // namespace

std::string RunSummary::to_json() const {
  return fmt::format(
      "{{\n"
      "  \"status\": \"{}\",\n"
      "  \"steps\": {},\n  \"thermal_substeps\": {},\n  \"end_time\": {:.17g},\n  \"wall_s\": {:.6g},\n"
      "  \"elements\": {},\n  \"nodes\": {},\n  \"dofs\": {},\n  \"ranks\": {},\n"
      "  \"ns_per_element_step\": {:.6g},\n  \"peak_rss_mb\": {:.6g},\n"
      "  \"max_kinetic_to_strain_energy_ratio\": {:.6g},\n  \"max_added_mass_ratio\": {:.6g},\n"
      "  \"energy\": {{\n    \"kinetic_J\": {:.9g},\n    \"strain_J\": {:.9g},\n    \"hourglass_J\": {:.9g},\n"
      "    \"plastic_work_J\": {:.9g},\n    \"boundary_heat_J\": {:.9g},\n    \"stored_enthalpy_change_J\": {:.9g}\n  }}\n"
      "}}\n",
      status, steps, thermal_substeps, end_time, wall_s, elements, nodes, dofs, ranks, ns_per_element_step,
      peak_rss_mb, energy.max_ke_se_ratio, energy.max_added_mass_ratio, energy.kinetic, energy.strain,
      energy.hourglass, energy.plastic_work, energy.boundary_heat, energy.stored_enthalpy_change);
}

RunSummary Simulation::run(const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const bool root = comm_.is_root();
  const TimeControl& tc = deck_.time;
  initialize();
  if (!opt.restart_dir.empty()) {
    read_checkpoint(opt.restart_dir / "checkpoint.bin");
    if (opt.stop_time > 0.0 && opt.stop_time <= time_)
      throw InputError("--stop-time " + std::to_string(opt.stop_time) + " s is not after the checkpoint time " +
                       std::to_string(time_) + " s of " + opt.restart_dir.string());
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
      pc.rebalance_interval > 0.0 && can_rebalance ? (std::floor(time_ / pc.rebalance_interval) + 1.0) * pc.rebalance_interval : 1e300;
  const double end = opt.stop_time > 0.0 ? std::min(opt.stop_time, tc.end_time) : tc.end_time;
  const bool stopping_early = opt.stop_time > 0.0 && opt.stop_time < tc.end_time;
  // A stop time ends the run at the first step boundary past it (never by shortening a step), so that a
  // restart from its checkpoint repeats the uninterrupted step sequence bit for bit.
  const std::vector<double> outs = output_times(deck_.output, tc.end_time);
  std::size_t next_out = 0;
  while (next_out < outs.size() && outs[next_out] <= time_ * (1.0 + 1e-12)) ++next_out;

  std::optional<ResultsWriter> writer;
  std::optional<LineProbes> probes;
  if (!opt.output_dir.empty()) {
    // Each rank writes its block of rows of the global mesh and of every field (no gather to rank 0).
    plan_output();
    const RowBlock n = output_node_block(), c = output_cell_block();
    writer.emplace(opt.output_dir, mesh_, comm_,
                   OutputPartition{{n.first, n.count}, {c.first, c.count}, {}, /*mesh_is_global=*/true});
    if (!deck_.output.probes.empty()) probes.emplace(mesh_, deck_.output.probes);
  }
  OutputFields fields;
  int output_index = 0;
  auto write_output = [&]() {
    if (!writer) return;
    fields.collect(*this, deck_.output, probes.has_value());
    writer->write_step(time_, fields.nodes, fields.cells);
    if (probes && root) probes->write(opt.output_dir, output_index, time_, fields.probe_nodes, fields.probe_cells);
    ++output_index;
  };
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
  const double t0 = time_;
  double next_checkpoint = tc.checkpoint_every > 0.0 ? (std::floor(time_ / tc.checkpoint_every) + 1.0) * tc.checkpoint_every : 1e300;
  bool warned_ratio = false;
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
  };
  try {
    while (next_out < outs.size() && (stopping_early ? time_ < end : time_ < end * (1.0 - 1e-14))) {
      if (interrupt_requested) {
        sum.interrupted = true;
        sum.status = "interrupted";
        break;
      }
      if (take_snapshot || steps_ % 100 == 0) {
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
      if (!warned_ratio && energy_.max_ke_se_ratio > tc.energy_ratio_warning) {
        warned_ratio = true;
        if (root)
          std::fprintf(stderr,
                       "meniscus: warning: kinetic/strain energy ratio %.3g exceeds %.3g at t = %.6g s: inertia is "
                       "no longer negligible; lower time.target_dt\n",
                       energy_.max_ke_se_ratio, tc.energy_ratio_warning, time_);
      }
      if (opt.progress && root && (steps_ & 63) == 0) {
        const auto now = clock::now();
        const double since = std::chrono::duration<double>(now - last_progress).count();
        if (since >= tc.progress_interval) {
          last_progress = now;
          const double el = std::chrono::duration<double>(now - wall0).count();
          const double eta = time_ > t0 ? el * (end - time_) / (time_ - t0) : 0.0;
          const double se = energy_.strain + energy_.plastic_work;
          std::printf("  t %-10.5g s (%5.1f%%)  step %-9ld dt %.3e s [%s]  KE/SE %.2e  added mass %.3g  ETA %.0f s\n",
                      time_, 100.0 * time_ / end, steps_, dt_prev_, dt_control_.c_str(),
                      se > 0 ? energy_.kinetic / se : 0.0, energy_.added_mass_ratio, eta);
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
      write_output();
      writer->close();
      time_ = t_fail;
      snapshot.swap_with(model_);
      sum.status = std::string("failed: ") + e.what();
      if (root) {
        std::ofstream(opt.output_dir / "summary.json") << sum.to_json();
        std::fprintf(stderr, "meniscus: wrote the last good state (t = %.9g s) to %s\n", snapshot_time,
                     (opt.output_dir / "results.h5").c_str());
      }
    }
    throw;
  }
  std::signal(SIGINT, previous_handler);
  fill(std::chrono::duration<double>(clock::now() - wall0).count());
  if (sum.interrupted) write_output();
  if (!sum.interrupted && stopping_early) sum.status = "stopped";  // at --stop-time, with a checkpoint
  if (!opt.output_dir.empty() && (sum.interrupted || opt.stop_time > 0.0 || tc.checkpoint_every > 0.0))
    write_checkpoint(opt.output_dir / "checkpoint.bin");
  if (writer) writer->close();

  if (root && !opt.output_dir.empty()) std::ofstream(opt.output_dir / "summary.json") << sum.to_json();
  return sum;
}

}  // namespace meniscus
