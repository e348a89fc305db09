// SPDX-License-Identifier: MIT
// Checkpoint/restart in global numbering: rank 0 gathers every array the next step reads and writes one file;
// on restart every rank reads it and takes its own rows, so a checkpoint written by N ranks restarts on M.
// Values are raw doubles (native endianness): a restart continues bit for bit.
#include <cstring>
#include <fstream>
#include <type_traits>

#include "meniscus/core/error.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr char magic[8] = {'M', 'N', 'S', 'C', 'K', 'P', 'T', '3'};
constexpr int node_row = 15;  // u v a f (3 each), mass, T, H
constexpr int cell_row = 10;  // stress (6), λ, μ, scaled density, liquid

struct Scalars {
  double time, dt_prev, dt_nominal;
  long steps, steps_since_scaling, thermal_substeps;
  double enthalpy0, ke_checkpoint, added_mass_ratio, initial_limit, mech_dt, thermal_dt, gps_force, gps_stiffness;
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
  // Mold contact: each rank's exact state (friction, mold translation) as one blob, in rank order. A restart
  // on the same number of ranks reloads it exactly; on another number the molds are re-set at the restart time.
  std::vector<char> contact_blob;
  for (const MoldContact& c : contacts_) c.save(contact_blob);
  const std::vector<std::vector<char>> contact_blobs = gather_blobs(comm_, contact_blob);
  if (!comm_.is_root()) return;
  const Scalars sc{time_, dt_prev_, dt_nominal_, steps_, steps_since_scaling_, thermal_substeps_, enthalpy0_,
                   ke_checkpoint_, added_mass_ratio_, initial_limit_, mech_limit_.dt, thermal_limit_.dt, sums_.gps_force,
                   sums_.gps_stiffness, energy_, m.out_of_plane};
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    if (!os) throw InputError("cannot write checkpoint " + tmp.string());
    os.write(magic, sizeof magic);
    put(os, sc);
    const std::uint64_t nt = tie_force_.size();
    put(os, nt);
    for (std::size_t k = 0; k < nt; ++k) put(os, tie_force_[k]), put(os, tie_mass_[k]);
    put_bytes(os, nodes);
    for (std::size_t b = 0; b < cells.size(); ++b) put_bytes(os, cells[b]), put_bytes(os, states[b]);
    const std::uint64_t ranks = contact_blobs.size();
    put(os, ranks);
    for (const auto& blob : contact_blobs) put_bytes(os, blob);
    if (!os) throw InputError("cannot write checkpoint " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void Simulation::read_checkpoint(const std::filesystem::path& file) {
  In in{std::ifstream(file, std::ios::binary), file};
  if (!in.is) throw InputError(file.string() + ": cannot open checkpoint");
  char head[8];
  in.is.read(head, sizeof head);
  if (!in.is || std::memcmp(head, magic, sizeof magic) != 0) throw InputError(file.string() + ": not a Meniscus checkpoint");
  Model& m = model_;
  Scalars sc;
  in.get(sc);
  time_ = sc.time, dt_prev_ = sc.dt_prev, dt_nominal_ = sc.dt_nominal, steps_ = sc.steps;
  steps_since_scaling_ = sc.steps_since_scaling, thermal_substeps_ = sc.thermal_substeps;
  enthalpy0_ = sc.enthalpy0, ke_checkpoint_ = sc.ke_checkpoint, added_mass_ratio_ = sc.added_mass_ratio;
  initial_limit_ = sc.initial_limit;
  mech_limit_.dt = sc.mech_dt, thermal_limit_.dt = sc.thermal_dt;
  sums_.gps_force = sc.gps_force, sums_.gps_stiffness = sc.gps_stiffness;
  energy_ = sc.energy;
  m.out_of_plane = sc.out_of_plane;
  std::uint64_t nt = 0;
  in.get(nt);
  if (nt != m.ties.size()) throw InputError(file.string() + ": checkpoint does not match this deck (ties)");
  tie_force_.resize(nt);
  tie_mass_.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) in.get(tie_force_[k]), in.get(tie_mass_[k]);
  const std::vector<char> nodes = in.bytes(static_cast<std::uint64_t>(mesh_.num_nodes()) * node_row * 8);
  for (int i = 0; i < m.num_nodes; ++i) {
    double r[node_row];
    std::memcpy(r, &nodes[static_cast<std::size_t>(dist_.node_global[i]) * node_row * 8], sizeof r);
    int k = 0;
    for (auto* a : {&m.u, &m.v, &m.a, &m.f})
      for (int d = 0; d < 3; ++d) (*a)[static_cast<std::size_t>(i) * 3 + d] = r[k++];
    m.mass[i] = r[12], m.T[i] = r[13], m.H[i] = r[14];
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
  // Mold contact state (see write_checkpoint).
  std::uint64_t ranks = 0;
  in.get(ranks);
  std::vector<char> mine;
  for (std::uint64_t r = 0; r < ranks; ++r) {
    std::uint64_t n = 0;
    in.get(n);
    std::vector<char> blob = in.bytes_of(n);
    if (static_cast<int>(r) == comm_.rank()) mine = std::move(blob);
  }
  if (ranks == static_cast<std::uint64_t>(comm_.size())) {
    std::size_t offset = 0;
    for (MoldContact& c : contacts_) c.load(mine, offset);
  } else {
    for (MoldContact& c : contacts_) c.restart_at(time_);
  }
}

}  // namespace meniscus
