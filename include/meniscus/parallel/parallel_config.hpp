// SPDX-License-Identifier: MIT
// The deck's [parallel] table: domain decomposition under mpirun.
#pragma once

namespace meniscus {

struct ParallelConfig {
  double solid_cell_weight = 2.0;   ///< partition weight of a cell holding solid or mushy material (liquid: 1)
  double rebalance_interval = 0.0;  ///< s of simulated time between repartitions from the state; 0 = never
};

}  // namespace meniscus
