// SPDX-License-Identifier: MIT
// Checkpoint/restart: every array and counter that the next step reads, written raw (native endianness), so a
// restarted run continues bit for bit. The mesh and deck are re-read from the deck, and their sizes checked.
#include <cstring>
#include <fstream>
#include <type_traits>

#include "meniscus/core/error.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr char magic[8] = {'M', 'N', 'S', 'C', 'K', 'P', 'T', '1'};

struct Writer {
  std::ofstream& os;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    os.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = v.size();
    pod(n);
    os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  }
};

struct Reader {
  std::ifstream& is;
  const std::filesystem::path& file;
  template <class T>
  void pod(T& v) {
    is.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is) throw InputError(file.string() + ": truncated checkpoint");
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n != v.size())
      throw InputError(file.string() + ": checkpoint does not match this deck and mesh (array of " +
                       std::to_string(n) + " entries where " + std::to_string(v.size()) + " are expected)");
    is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!is) throw InputError(file.string() + ": truncated checkpoint");
  }
};

template <class IO>
void transfer_model(IO& io, auto& m) {
  io.vec(m.u), io.vec(m.v), io.vec(m.a), io.vec(m.f), io.vec(m.mass), io.vec(m.T), io.vec(m.H), io.vec(m.heat);
  io.pod(m.out_of_plane);
  for (auto& b : m.blocks) {
    io.vec(b.stress), io.vec(b.lame_lambda), io.vec(b.lame_mu), io.vec(b.scaled_density), io.vec(b.liquid);
    std::visit([&](auto& mp) { io.vec(mp.old_state), io.vec(mp.new_state); }, b.material);
  }
}

}  // namespace

void Simulation::write_checkpoint(const std::filesystem::path& file) const {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    if (!os) throw InputError("cannot write checkpoint " + tmp.string());
    Writer w{os};
    os.write(magic, sizeof magic);
    w.pod(time_), w.pod(dt_prev_), w.pod(dt_nominal_), w.pod(steps_), w.pod(steps_since_scaling_), w.pod(thermal_substeps_);
    w.pod(enthalpy0_), w.pod(ke_checkpoint_), w.pod(energy_), w.pod(sums_.gps_force), w.pod(sums_.gps_stiffness);
    w.pod(mech_limit_), w.pod(thermal_limit_);
    transfer_model(w, model_);
    if (!os) throw InputError("cannot write checkpoint " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void Simulation::read_checkpoint(const std::filesystem::path& file) {
  std::ifstream is(file, std::ios::binary);
  if (!is) throw InputError(file.string() + ": cannot open checkpoint");
  char head[8];
  is.read(head, sizeof head);
  if (!is || std::memcmp(head, magic, sizeof magic) != 0) throw InputError(file.string() + ": not a Meniscus checkpoint");
  Reader r{is, file};
  r.pod(time_), r.pod(dt_prev_), r.pod(dt_nominal_), r.pod(steps_), r.pod(steps_since_scaling_), r.pod(thermal_substeps_);
  r.pod(enthalpy0_), r.pod(ke_checkpoint_), r.pod(energy_), r.pod(sums_.gps_force), r.pod(sums_.gps_stiffness);
  r.pod(mech_limit_), r.pod(thermal_limit_);
  transfer_model(r, model_);
}

}  // namespace meniscus
