// SPDX-License-Identifier: MIT
// GoogleTest main for Meniscus: every test binary is an MPI program (parallel HDF5, communicators).
#include <gtest/gtest.h>

#include "meniscus/parallel/communicator.hpp"

int main(int argc, char** argv) {
  meniscus::MpiSession mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
