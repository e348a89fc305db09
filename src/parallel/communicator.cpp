// SPDX-License-Identifier: MIT
#include "meniscus/parallel/communicator.hpp"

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

void Communicator::barrier() const { MPI_Barrier(comm_); }

}  // namespace meniscus
