// SPDX-License-Identifier: MIT
// The one place that knows about MPI. Physics kernels never call MPI; they ask a Communicator for reductions.
// A run without mpirun is simply a communicator of size 1.
#pragma once
#include <mpi.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meniscus/core/exact_sum.hpp"

namespace meniscus {

/// RAII MPI_Init/MPI_Finalize. Create one in main() (or a test main) before anything else.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

class Communicator {
 public:
  static Communicator world();
  explicit Communicator(MPI_Comm comm) : comm_(comm) {}

  int rank() const;
  int size() const;
  bool is_root() const { return rank() == 0; }
  MPI_Comm raw() const { return comm_; }

  double min(double local) const;  ///< MPI_Allreduce(MIN)
  double max(double local) const;  ///< MPI_Allreduce(MAX)
  double sum(double local) const;  ///< MPI_Allreduce(SUM)
  void sum(std::span<double> values) const;  ///< in place, MPI_Allreduce(SUM)
  void min(std::span<double> values) const;  ///< in place, MPI_Allreduce(MIN)
  /// In place: exact totals over the ranks (one MPI_Allreduce of their int64 digits; `scratch` is reused so
  /// that a call in the time step does not allocate).
  void sum(std::span<ExactSum> values, std::vector<std::int64_t>& scratch) const;
  /// The rank with the smallest `flag` (ties: lowest rank) sends `text` to everyone.
  std::string broadcast_from_lowest(bool has_it, const std::string& text) const;
  void barrier() const;
  /// Ends every rank of the job at once with exit status `code` (MPI_Abort): for a failure one rank meets inside
  /// a collective operation, where waiting for the others to agree could hang.
  [[noreturn]] void abort(int code) const;

 private:
  MPI_Comm comm_;
};

}  // namespace meniscus
