// SPDX-License-Identifier: MIT
// Checkpoint/restart in global numbering: rank 0 gathers every array the next step reads and writes one file;
// on restart every rank reads it and takes its own rows, so a checkpoint written by N ranks restarts on M.
// Values are raw doubles (native endianness): a restart continues bit for bit.
#include <cstring>
#include <fstream>
#include <string>
#include <type_traits>

#include "meniscus/core/error.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/checkpoint_identity.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr char magic[8] = {'M', 'N', 'S', 'C', 'K', 'P', 'T', '6'};
constexpr int node_row = 18;  // u v a f (3 each), mass, T, H, u at the audit window's start (3)
constexpr int cell_row = 10;  // stress (6), λ, μ, scaled density, liquid

struct Scalars {
  double time, dt_prev, dt_nominal;
  long steps, steps_since_scaling, thermal_substeps;
  double enthalpy0, ke_checkpoint, added_mass_ratio, initial_limit, mech_dt, thermal_dt, gps_force, gps_stiffness;
  double auto_dt, window_t0, window_ez0;
  EnergyAudit energy;
  OutOfPlane out_of_plane;
};
static_assert(std::is_trivially_copyable_v<Scalars>);

template <class T>
void put(std::ofstream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
void put_bytes(std::ofstream& os, const std::vector<char>& b) {
  const std::uint64_t n = b.size();
  put(os, n);
  os.write(b.data(), static_cast<std::streamsize>(n));
}

struct In {
  std::ifstream is;
  std::filesystem::path file;
  template <class T>
  void get(T& v) {
    is.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is) throw InputError(file.string() + ": truncated checkpoint");
  }
  std::vector<char> bytes_of(std::uint64_t n) {
    std::vector<char> b(n);
    is.read(b.data(), static_cast<std::streamsize>(n));
    if (!is) throw InputError(file.string() + ": truncated checkpoint");
    return b;
  }
  std::vector<char> bytes(std::uint64_t expected) {
    std::uint64_t n = 0;
    get(n);
    if (n != expected)
      throw InputError(file.string() + ": checkpoint does not match this deck and mesh (" + std::to_string(n) +
                       " bytes where " + std::to_string(expected) + " are expected)");
    std::vector<char> b(n);
    is.read(b.data(), static_cast<std::streamsize>(n));
    if (!is) throw InputError(file.string() + ": truncated checkpoint");
    return b;
  }
};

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
      const Scalars sc{time_, dt_prev_, dt_nominal_, steps_, steps_since_scaling_, thermal_substeps_, enthalpy0_,
                       ke_checkpoint_, energy_.added_mass_ratio, initial_limit_, mech_limit_.dt, thermal_limit_.dt,
                       totals_.out_of_plane_force, totals_.out_of_plane_stiffness, auto_dt_, window_t0_, window_ez0_, energy_,
                       m.out_of_plane};
      const std::filesystem::path tmp = file.string() + ".tmp";
      {
        std::ofstream os(tmp, std::ios::binary);
        if (!os) throw InputError("cannot write checkpoint " + tmp.string());
        os.write(magic, sizeof magic);
        const std::string identity = checkpoint_identity(deck_, mesh_, run_id_).serialize();
        put_bytes(os, std::vector<char>(identity.begin(), identity.end()));
        put(os, sc);
        const std::uint64_t nt = totals_.tie_force.size();
        put(os, nt);
        for (std::size_t k = 0; k < nt; ++k) put(os, totals_.tie_force[k]), put(os, masses_.tie_mass[k]);
        put_bytes(os, nodes);
        for (std::size_t b = 0; b < cells.size(); ++b) put_bytes(os, cells[b]), put_bytes(os, states[b]);
        const std::uint64_t nc = contacts_.size();
        put(os, nc);
        for (std::size_t k = 0; k < nc; ++k) put(os, contact_heads[k]), put_bytes(os, contact_rows[k]);
        if (implicit_) put(os, implicit_->state);  // the implicit step controller and counters, last
        if (!os) throw InputError("cannot write checkpoint " + tmp.string());
      }
      std::filesystem::rename(tmp, file);
    } catch (const std::exception& ex) {
      error = ex.what();
    }
  }
  const std::string message = comm_.broadcast_from_lowest(!error.empty(), error);
  if (!message.empty()) throw InputError(message);
}

void Simulation::read_checkpoint(const std::filesystem::path& file) {
  In in{std::ifstream(file, std::ios::binary), file};
  if (!in.is) throw InputError(file.string() + ": cannot open checkpoint");
  char head[8];
  in.is.read(head, sizeof head);
  if (!in.is || std::memcmp(head, magic, sizeof magic - 1) != 0) throw InputError(file.string() + ": not a Meniscus checkpoint");
  if (head[7] != magic[7])
    throw InputError(file.string() + ": checkpoint format " + std::string(1, head[7]) + " of another Meniscus version (this one reads format " +
                     std::string(1, magic[7]) + "); rerun from the start or restart with that version");
  // The mesh and the model part of the deck must be those the checkpoint was written with (checkpoint_identity.hpp).
  std::uint64_t identity_size = 0;
  in.get(identity_size);
  if (identity_size > (1u << 30)) throw InputError(file.string() + ": not a Meniscus checkpoint (corrupt header)");
  const std::vector<char> identity_text = in.bytes_of(identity_size);
  const CheckpointIdentity saved = CheckpointIdentity::parse(std::string(identity_text.begin(), identity_text.end()));
  const std::string mismatch = describe_mismatch(saved, checkpoint_identity(deck_, mesh_, saved.run_id));
  if (!mismatch.empty()) throw InputError(file.string() + ": does not match this run: " + mismatch);
  run_id_ = saved.run_id;
  Model& m = model_;
  Scalars sc;
  in.get(sc);
  time_ = sc.time, dt_prev_ = sc.dt_prev, dt_nominal_ = sc.dt_nominal, steps_ = sc.steps;
  steps_since_scaling_ = sc.steps_since_scaling, thermal_substeps_ = sc.thermal_substeps;
  enthalpy0_ = sc.enthalpy0, ke_checkpoint_ = sc.ke_checkpoint;
  initial_limit_ = sc.initial_limit;
  mech_limit_.dt = sc.mech_dt, thermal_limit_.dt = sc.thermal_dt;
  totals_.out_of_plane_force = sc.gps_force, totals_.out_of_plane_stiffness = sc.gps_stiffness;
  auto_dt_ = sc.auto_dt, window_t0_ = sc.window_t0, window_ez0_ = sc.window_ez0;
  energy_ = sc.energy;
  energy_.added_mass_ratio = sc.added_mass_ratio;
  m.out_of_plane = sc.out_of_plane;
  std::uint64_t nt = 0;
  in.get(nt);
  if (nt != m.ties.size()) throw InputError(file.string() + ": checkpoint does not match this deck (ties)");
  totals_.tie_force.resize(nt);
  masses_.tie_mass.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) in.get(totals_.tie_force[k]), in.get(masses_.tie_mass[k]);
  const std::vector<char> nodes = in.bytes(static_cast<std::uint64_t>(mesh_.num_nodes()) * node_row * 8);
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
    const std::vector<char> cells = in.bytes(gcells * cell_row * 8);
    for (int c = 0; c < b.num_cells(); ++c) {
      const std::int64_t g = dist_.cell_global[b.first_cell + c] - gb->first_cell;
      double r[cell_row];
      std::memcpy(r, &cells[static_cast<std::size_t>(g) * cell_row * 8], sizeof r);
      for (int k = 0; k < 6; ++k) b.stress[c * 6 + k] = r[k];
      b.lame_lambda[c] = r[6], b.lame_mu[c] = r[7], b.scaled_density[c] = r[8];
      b.liquid[c] = static_cast<std::uint8_t>(r[9]);
    }
    std::visit(
        [&](auto& mp) {
          const std::size_t row = sizeof(mp.old_state[0]) * b.geometry.points;
          const std::vector<char> st = in.bytes(gcells * row);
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
  if (nc != contacts_.size()) throw InputError(file.string() + ": checkpoint does not match this deck (contacts)");
  constexpr int crow = MoldContact::node_state_width + 1;
  for (MoldContact& c : contacts_) {
    std::array<double, 4> head{};
    in.get(head);
    const std::vector<char> rows = in.bytes(static_cast<std::uint64_t>(mesh_.num_nodes()) * crow * 8);
    std::vector<double> state;
    for (int node : c.nodes()) {
      double r[crow];
      std::memcpy(r, &rows[static_cast<std::size_t>(dist_.node_global[node]) * crow * 8], sizeof r);
      if (r[0] != 1.0)
        throw InputError(file.string() + ": checkpoint does not match this deck (node " +
                         std::to_string(mesh_.node_source_ids.empty() ? dist_.node_global[node]
                                                                      : mesh_.node_source_ids[dist_.node_global[node]]) +
                         " is not a contact node there)");
      state.insert(state.end(), r + 1, r + crow);
    }
    c.restore_mold({head[0], head[1], head[2]}, comm_.is_root() ? head[3] : 0.0);  // the total counted once
    c.load_node_state(state);
  }
  if (implicit_) in.get(implicit_->state);
}

}  // namespace meniscus
