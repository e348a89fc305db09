// SPDX-License-Identifier: MIT
// Checkpoint/restart in global numbering: rank 0 gathers every array the next step reads and writes one file;
// on restart every rank reads it and takes its own rows, so a checkpoint written by N ranks restarts on M.
// Values are raw doubles (native endianness): a restart continues bit for bit.
//
// Format 6, in order:
//   "MNSCKPT6"
//   the run's identity (u64 length + CheckpointIdentity::serialize(): run id, mesh hash with the node and cell
//     counts, the model part of the resolved deck) — a restart on another mesh or model is refused, naming it
//   the scalars (time, steps, step limits, energy audit, out-of-plane DOF)
//   ties (u64 count, then force and mass per tie)
//   nodes, then per block its cells and material states, then per contact its head and node rows: each an array
//     of rows in global order (u64 byte count + bytes)
//   with the implicit stepper, its step controller and counters
//   the FNV-1a checksum (u64) of every byte before it
// Writing goes through checkpoint.bin.tmp, fsync and rename (durable_file.hpp): a run killed or out of disk while
// writing keeps its previous checkpoint whole. Reading first verifies the checksum over the whole file, so a
// truncated or altered file is refused before any of it is used; then every count is checked against this
// deck and mesh before anything is allocated or copied.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "meniscus/core/error.hpp"
#include "meniscus/core/hash.hpp"
#include "meniscus/io/durable_file.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/checkpoint_identity.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr char magic[8] = {'M', 'N', 'S', 'C', 'K', 'P', 'T', '6'};
constexpr int node_row = 18;  // u v a f (3 each), mass, T, H, u at the audit window's start (3)
constexpr int cell_row = 10;  // stress (6), λ, μ, scaled density, liquid
constexpr std::size_t max_identity = 64u << 20;  // bytes; far above any deck, far below a bad length's harm

/// Every double the step carries from one increment to the next. No bool and no padding-sensitive member: a
/// damaged file can put any bits here without undefined behaviour (out_of_plane.active comes from the deck).
struct Scalars {
  double time, dt_prev, dt_nominal;
  long steps, steps_since_scaling, thermal_substeps;
  double enthalpy0, ke_checkpoint, added_mass_ratio, initial_limit, mech_dt, thermal_dt, gps_force, gps_stiffness;
  double auto_dt, window_t0, window_ez0;
  EnergyAudit energy;
  double oop_strain, oop_rate, oop_acceleration, oop_mass, oop_stiffness, oop_force;
};
static_assert(std::is_trivially_copyable_v<Scalars>);
static_assert(std::is_trivially_copyable_v<EnergyAudit>);

/// Appends to the temporary file and to the checksum.
struct Out {
  AtomicFile file;
  Fnv1a hash;
  void bytes(const void* p, std::size_t n) {
    hash.add(p, n);
    file.write(p, n);
  }
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void array(const std::vector<char>& b) {
    put(static_cast<std::uint64_t>(b.size()));
    bytes(b.data(), b.size());
  }
  void finish() {
    const std::uint64_t sum = hash.value();
    file.write(&sum, sizeof sum);
    file.commit();
  }
};

/// Reads a checkpoint whose checksum has been verified; every read is bounded by the bytes left.
struct In {
  std::ifstream is;
  std::string name;
  std::uint64_t left = 0;  ///< bytes before the checksum not yet read

  [[noreturn]] void truncated() const { throw InputError(name + ": truncated checkpoint"); }
  void bytes(void* p, std::uint64_t n) {
    if (n > left) truncated();
    is.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
    if (!is) truncated();
    left -= n;
  }
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  /// An array whose byte count this deck and mesh fix: anything else is another problem's checkpoint.
  std::vector<char> array(std::uint64_t expected, const char* what) {
    std::uint64_t n = 0;
    get(n);
    if (n != expected)
      throw InputError(fmt::format("{}: checkpoint does not match this deck and mesh ({}: {} bytes where {} are "
                                   "expected)", name, what, n, expected));
    std::vector<char> b(n);
    bytes(b.data(), n);
    return b;
  }
};

/// Checks the trailing checksum of `file` (size bytes) by streaming it once. Throws InputError.
void verify_checksum(std::ifstream& is, const std::string& name, std::uint64_t size) {
  if (size < sizeof magic + sizeof(std::uint64_t)) throw InputError(name + ": truncated checkpoint");
  Fnv1a h;
  std::vector<char> chunk(1 << 20);
  is.seekg(0);
  for (std::uint64_t left = size - sizeof(std::uint64_t); left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, chunk.size()));
    is.read(chunk.data(), static_cast<std::streamsize>(n));
    if (!is) throw InputError(name + ": cannot read the checkpoint");
    h.add(chunk.data(), n);
    left -= n;
  }
  std::uint64_t stored = 0;
  is.read(reinterpret_cast<char*>(&stored), sizeof stored);
  if (!is) throw InputError(name + ": cannot read the checkpoint");
  if (stored != h.value())
    throw InputError(fmt::format("{}: damaged checkpoint (its checksum does not match its contents: the file was "
                                 "truncated or altered after it was written); restart from an earlier copy or rerun",
                                 name));
  is.seekg(static_cast<std::streamoff>(sizeof magic));
}

bool finite_scalars(const Scalars& s) {
  for (double v : {s.time, s.enthalpy0, s.ke_checkpoint, s.added_mass_ratio, s.gps_force, s.gps_stiffness,
                   s.oop_strain, s.oop_rate, s.oop_acceleration, s.oop_mass, s.oop_stiffness, s.oop_force})
    if (!std::isfinite(v)) return false;
  // Steps and step limits may be `unlimited` (+inf: the implicit method has no stability limit), never NaN or < 0.
  for (double v : {s.dt_prev, s.dt_nominal, s.mech_dt, s.thermal_dt})
    if (std::isnan(v) || v < 0.0) return false;
  return s.time >= 0.0 && s.steps >= 0 && s.steps_since_scaling >= 0 && s.thermal_substeps >= 0;
}

}  // namespace

void Simulation::write_checkpoint(const std::filesystem::path& file) const {
  const Model& m = model_;
  // Nodes (owned rows, global ids).
  std::vector<double> rows;
  std::vector<std::int64_t> ids;
  for (int i : dist_.owned_nodes) {
    for (const auto* a : {&m.u, &m.v, &m.a, &m.f})
      for (int d = 0; d < 3; ++d) rows.push_back((*a)[static_cast<std::size_t>(i) * 3 + d]);
    rows.insert(rows.end(), {m.mass[i], m.T[i], m.H[i]});
    for (int d = 0; d < 3; ++d) rows.push_back(window_u0_[static_cast<std::size_t>(i) * 3 + d]);
    ids.push_back(dist_.node_global[i]);
  }
  const std::vector<char> nodes = gather_rows(comm_, {reinterpret_cast<const char*>(rows.data()), rows.size() * 8},
                                              node_row * 8, ids, mesh_.num_nodes());
  std::vector<std::vector<char>> cells, states;
  for (const Block& b : m.blocks) {
    const CellBlock* gb = mesh_.find_block(b.name);
    const int gcells = gb->num_cells(mesh_.kind);
    std::vector<double> cr;
    std::vector<std::int64_t> cid;
    for (int c = 0; c < b.num_cells(); ++c) {
      cr.insert(cr.end(), b.stress.begin() + c * 6, b.stress.begin() + c * 6 + 6);
      cr.insert(cr.end(), {b.lame_lambda[c], b.lame_mu[c], b.scaled_density[c], static_cast<double>(b.liquid[c])});
      cid.push_back(dist_.cell_global[b.first_cell + c] - gb->first_cell);
    }
    cells.push_back(gather_rows(comm_, {reinterpret_cast<const char*>(cr.data()), cr.size() * 8}, cell_row * 8, cid, gcells));
    std::visit(
        [&](const auto& mp) {
          const std::size_t row = sizeof(mp.old_state[0]) * b.geometry.points;
          states.push_back(gather_rows(comm_, {reinterpret_cast<const char*>(mp.old_state.data()), mp.old_state.size() * sizeof(mp.old_state[0])},
                                       row, cid, gcells));
        },
        b.material);
  }
  // Mold contact, in global numbering like the nodes: per contact the mold state and the total friction work, then
  // one row per global node (a flag, 1 for a contact node, and its state), so any rank count restarts exactly.
  constexpr int crow = MoldContact::node_state_width + 1;
  std::vector<std::array<double, 4>> contact_heads;
  std::vector<std::vector<char>> contact_rows;
  for (const MoldContact& c : contacts_) {
    std::vector<double> state, cr;
    c.save_node_state(state);
    std::vector<std::int64_t> cid;
    for (std::size_t k = 0; k < c.nodes().size(); ++k) {
      cr.push_back(1.0);
      cr.insert(cr.end(), state.begin() + k * MoldContact::node_state_width,
                state.begin() + (k + 1) * MoldContact::node_state_width);
      cid.push_back(dist_.node_global[c.nodes()[k]]);
    }
    const std::array<double, 3> mold = c.mold_state();
    contact_heads.push_back({mold[0], mold[1], mold[2], comm_.sum(c.sums().friction_work)});
    contact_rows.push_back(gather_rows(comm_, {reinterpret_cast<const char*>(cr.data()), cr.size() * 8}, crow * 8, cid,
                                       mesh_.num_nodes()));
  }
  // Rank 0 writes; every rank then learns whether it could, so that none goes on waiting for a rank that gave up.
  std::string error;
  if (comm_.is_root()) {
    try {
      const OutOfPlane& op = m.out_of_plane;
      const Scalars sc{time_, dt_prev_, dt_nominal_, steps_, steps_since_scaling_, thermal_substeps_, enthalpy0_,
                       ke_checkpoint_, energy_.added_mass_ratio, initial_limit_, mech_limit_.dt, thermal_limit_.dt,
                       totals_.out_of_plane_force, totals_.out_of_plane_stiffness, auto_dt_, window_t0_, window_ez0_, energy_,
                       op.strain, op.rate, op.acceleration, op.mass, op.stiffness, op.force};
      const std::string identity = checkpoint_identity(deck_, mesh_, run_id_).serialize();
      Out os{AtomicFile(file), {}};
      os.bytes(magic, sizeof magic);
      os.put(static_cast<std::uint64_t>(identity.size()));
      os.bytes(identity.data(), identity.size());
      os.put(sc);
      const std::vector<double>& tie_force = totals_.tie_force;
      os.put(static_cast<std::uint64_t>(tie_force.size()));
      for (std::size_t k = 0; k < tie_force.size(); ++k) os.put(tie_force[k]), os.put(masses_.tie_mass[k]);
      os.array(nodes);
      for (std::size_t b = 0; b < cells.size(); ++b) os.array(cells[b]), os.array(states[b]);
      os.put(static_cast<std::uint64_t>(contacts_.size()));
      for (std::size_t k = 0; k < contacts_.size(); ++k) os.put(contact_heads[k]), os.array(contact_rows[k]);
      if (implicit_) os.put(implicit_->state);  // the implicit step controller and counters, last
      os.finish();
    } catch (const std::exception& ex) {
      error = ex.what();
    }
  }
  const std::string message = comm_.broadcast_from_lowest(!error.empty(), error);
  if (!message.empty()) throw OutputError(message);
}

void Simulation::read_checkpoint(const std::filesystem::path& file) {
  In in{std::ifstream(file, std::ios::binary), file.string()};
  if (!in.is) throw InputError(in.name + ": cannot open checkpoint");
  char head[8];
  in.is.read(head, sizeof head);
  if (!in.is || std::memcmp(head, magic, sizeof magic - 1) != 0) throw InputError(in.name + ": not a Meniscus checkpoint");
  if (head[7] != magic[7])
    throw InputError(in.name + ": checkpoint format " + std::string(1, head[7]) + " of another Meniscus version (this one reads format " +
                     std::string(1, magic[7]) + "); rerun from the start or restart with that version");
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(in.name + ": cannot read the checkpoint: " + ec.message());
  verify_checksum(in.is, in.name, size);
  in.left = size - sizeof magic - sizeof(std::uint64_t);

  // The mesh and the model part of the deck must be those the checkpoint was written with (checkpoint_identity.hpp).
  std::uint64_t identity_size = 0;
  in.get(identity_size);
  if (identity_size > std::min<std::uint64_t>(in.left, max_identity)) in.truncated();
  std::string identity(identity_size, '\0');
  in.bytes(identity.data(), identity_size);
  CheckpointIdentity saved;
  try {
    saved = CheckpointIdentity::parse(identity);
  } catch (const std::exception&) {  // std::stoull on a damaged hash: the checksum held, so another writer's file
    throw InputError(in.name + ": not a Meniscus checkpoint (its identity cannot be read)");
  }
  const std::string mismatch = describe_mismatch(saved, checkpoint_identity(deck_, mesh_, saved.run_id));
  if (!mismatch.empty()) throw InputError(in.name + ": does not match this run: " + mismatch);
  run_id_ = saved.run_id;

  Model& m = model_;
  Scalars sc;
  in.get(sc);
  if (!finite_scalars(sc)) throw InputError(in.name + ": checkpoint holds a non-finite or negative time or step count");
  time_ = sc.time, dt_prev_ = sc.dt_prev, dt_nominal_ = sc.dt_nominal, steps_ = sc.steps;
  steps_since_scaling_ = sc.steps_since_scaling, thermal_substeps_ = sc.thermal_substeps;
  enthalpy0_ = sc.enthalpy0, ke_checkpoint_ = sc.ke_checkpoint;
  initial_limit_ = sc.initial_limit;
  mech_limit_.dt = sc.mech_dt, thermal_limit_.dt = sc.thermal_dt;
  totals_.out_of_plane_force = sc.gps_force, totals_.out_of_plane_stiffness = sc.gps_stiffness;
  auto_dt_ = sc.auto_dt, window_t0_ = sc.window_t0, window_ez0_ = sc.window_ez0;
  energy_ = sc.energy;
  energy_.added_mass_ratio = sc.added_mass_ratio;
  OutOfPlane& op = m.out_of_plane;
  op.strain = sc.oop_strain, op.rate = sc.oop_rate, op.acceleration = sc.oop_acceleration;
  op.mass = sc.oop_mass, op.stiffness = sc.oop_stiffness, op.force = sc.oop_force;
  std::uint64_t nt = 0;
  in.get(nt);
  if (nt != m.ties.size()) throw InputError(in.name + ": checkpoint does not match this deck (ties)");
  totals_.tie_force.resize(nt);
  masses_.tie_mass.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) in.get(totals_.tie_force[k]), in.get(masses_.tie_mass[k]);
  const std::vector<char> nodes = in.array(static_cast<std::uint64_t>(mesh_.num_nodes()) * node_row * 8, "nodes");
  for (int i = 0; i < m.num_nodes; ++i) {
    double r[node_row];
    std::memcpy(r, &nodes[static_cast<std::size_t>(dist_.node_global[i]) * node_row * 8], sizeof r);
    int k = 0;
    for (auto* a : {&m.u, &m.v, &m.a, &m.f})
      for (int d = 0; d < 3; ++d) (*a)[static_cast<std::size_t>(i) * 3 + d] = r[k++];
    m.mass[i] = r[12], m.T[i] = r[13], m.H[i] = r[14];
    for (int d = 0; d < 3; ++d) window_u0_[static_cast<std::size_t>(i) * 3 + d] = r[15 + d];
  }
  refresh_inverses(m);
  for (Block& b : m.blocks) {
    const CellBlock* gb = mesh_.find_block(b.name);
    const std::uint64_t gcells = gb->num_cells(mesh_.kind);
    const std::vector<char> cells = in.array(gcells * cell_row * 8, "cells");
    for (int c = 0; c < b.num_cells(); ++c) {
      const std::int64_t g = dist_.cell_global[b.first_cell + c] - gb->first_cell;
      double r[cell_row];
      std::memcpy(r, &cells[static_cast<std::size_t>(g) * cell_row * 8], sizeof r);
      for (int k = 0; k < 6; ++k) b.stress[c * 6 + k] = r[k];
      b.lame_lambda[c] = r[6], b.lame_mu[c] = r[7], b.scaled_density[c] = r[8];
      if (r[9] != 0.0 && r[9] != 1.0) throw InputError(in.name + ": checkpoint holds a bad liquid-cell flag");
      b.liquid[c] = r[9] == 1.0 ? 1 : 0;
    }
    std::visit(
        [&](auto& mp) {
          const std::size_t row = sizeof(mp.old_state[0]) * b.geometry.points;
          const std::vector<char> st = in.array(gcells * row, "material states");
          for (int c = 0; c < b.num_cells(); ++c) {
            const std::int64_t g = dist_.cell_global[b.first_cell + c] - gb->first_cell;
            std::memcpy(reinterpret_cast<char*>(mp.old_state.data()) + static_cast<std::size_t>(c) * row,
                        &st[static_cast<std::size_t>(g) * row], row);
          }
        },
        b.material);
  }
  // Mold contact state (see write_checkpoint): the rows of this rank's contact nodes.
  std::uint64_t nc = 0;
  in.get(nc);
  if (nc != contacts_.size()) throw InputError(in.name + ": checkpoint does not match this deck (contacts)");
  constexpr int crow = MoldContact::node_state_width + 1;
  for (MoldContact& c : contacts_) {
    std::array<double, 4> chead{};
    in.get(chead);
    const std::vector<char> rows = in.array(static_cast<std::uint64_t>(mesh_.num_nodes()) * crow * 8, "contact nodes");
    std::vector<double> state;
    for (int node : c.nodes()) {
      double r[crow];
      std::memcpy(r, &rows[static_cast<std::size_t>(dist_.node_global[node]) * crow * 8], sizeof r);
      if (r[0] != 1.0)
        throw InputError(in.name + ": checkpoint does not match this deck (node " +
                         std::to_string(mesh_.node_source_ids.empty() ? dist_.node_global[node]
                                                                      : mesh_.node_source_ids[dist_.node_global[node]]) +
                         " is not a contact node there)");
      state.insert(state.end(), r + 1, r + crow);
    }
    c.restore_mold({chead[0], chead[1], chead[2]}, comm_.is_root() ? chead[3] : 0.0);  // the total counted once
    c.load_node_state(state);
  }
  if (implicit_) {
    in.get(implicit_->state);
    if (!(std::isfinite(implicit_->state.control.dt) && implicit_->state.control.dt >= 0.0))
      throw InputError(in.name + ": checkpoint holds a bad implicit step");
  }
  if (in.left != 0) throw InputError(fmt::format("{}: checkpoint has {} bytes more than this deck and mesh need", in.name, in.left));
}

}  // namespace meniscus
