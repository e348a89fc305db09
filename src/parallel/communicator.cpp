// SPDX-License-Identifier: MIT
#include "meniscus/parallel/communicator.hpp"

#include <algorithm>
#include <cstdlib>

namespace meniscus {

MpiSession::MpiSession(int* argc, char*** argv) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(argc, argv);
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

Communicator Communicator::world() { return Communicator(MPI_COMM_WORLD); }

int Communicator::rank() const {
  int r = 0;
  MPI_Comm_rank(comm_, &r);
  return r;
}

int Communicator::size() const {
  int s = 1;
  MPI_Comm_size(comm_, &s);
  return s;
}

double Communicator::min(double local) const {
  double g = local;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return g;
}

double Communicator::max(double local) const {
  double g = local;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return g;
}

double Communicator::sum(double local) const {
  double g = local;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return g;
}

void Communicator::sum(std::span<double> v) const {
  if (!v.empty()) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

void Communicator::sum(std::span<ExactSum> v, std::vector<std::int64_t>& scratch) const {
  if (size() == 1) return;
  constexpr std::size_t width = ExactSum::limbs + 1;
  scratch.resize(v.size() * width);
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].normalize();  // every limb in [0, 2^32): the ranks' limbs add without overflow
    std::copy(v[k].digits.begin(), v[k].digits.end(), scratch.begin() + static_cast<std::ptrdiff_t>(k * width));
  }
  if (!scratch.empty())
    MPI_Allreduce(MPI_IN_PLACE, scratch.data(), static_cast<int>(scratch.size()), MPI_INT64_T, MPI_SUM, comm_);
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::copy(scratch.begin() + static_cast<std::ptrdiff_t>(k * width),
              scratch.begin() + static_cast<std::ptrdiff_t>((k + 1) * width), v[k].digits.begin());
    v[k].normalize();
  }
}

void Communicator::min(std::span<double> v) const {
  if (!v.empty()) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN, comm_);
}

std::string Communicator::broadcast_from_lowest(bool has_it, const std::string& text) const {
  int mine = has_it ? rank() : size(), owner = 0;
  MPI_Allreduce(&mine, &owner, 1, MPI_INT, MPI_MIN, comm_);
  if (owner >= size()) return text;
  int n = static_cast<int>(text.size());
  MPI_Bcast(&n, 1, MPI_INT, owner, comm_);
  std::string out = rank() == owner ? text : std::string(static_cast<std::size_t>(n), ' ');
  MPI_Bcast(out.data(), n, MPI_CHAR, owner, comm_);
  return out;
}

void Communicator::barrier() const { MPI_Barrier(comm_); }

void Communicator::abort(int code) const {
  MPI_Abort(comm_, code);
  std::_Exit(code);  // MPI_Abort does not return; this keeps the promise if an MPI ever did
}

}  // namespace meniscus
