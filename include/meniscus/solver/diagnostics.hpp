// SPDX-License-Identifier: MIT
// Words for what went wrong: the cell, node or point a message names, with its gmsh tag, block and position
// (cells keep their gmsh tags on every rank, so a message means the same on any rank count).
#pragma once
#include <string>

#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/model/stable_step.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// "cell 1234 of block 'strand'" (the gmsh tag), or "no cell" for block < 0.
std::string describe_cell(const Model& model, int block, int cell);
/// "node 17 at (x, y, z) m, in cell … of block …".
std::string describe_node(const Model& model, int node);
/// The first node with a non-finite temperature, displacement or velocity.
std::string locate_non_finite(const Model& model);
/// The node with the largest speed.
std::string locate_fastest_node(const Model& model);
/// The cell that sets the global limit `global_dt`, named by the lowest rank that holds it. Collective.
std::string describe_limit(const Communicator& comm, const Model& model, const StableStep& local, double global_dt);
/// The first local-Newton failure of this rank's last update (sums.failed), at step `step` ending at `time`.
std::string describe_point_failure(const Model& model, const MechanicsSums& sums, long step, double time);

}  // namespace meniscus
