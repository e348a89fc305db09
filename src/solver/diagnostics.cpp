// SPDX-License-Identifier: MIT
#include "meniscus/solver/diagnostics.hpp"

#include <cmath>
#include <sstream>

namespace meniscus {

std::string describe_cell(const Model& m, int block, int cell) {
  if (block < 0) return "no cell";
  const Block& b = m.blocks[block];
  std::ostringstream s;
  s << "cell " << (b.source_ids.empty() ? cell : b.source_ids[cell]) << " of block '" << b.name << "'";
  return s.str();
}

std::string describe_node(const Model& m, int node) {
  const double* x = node3(m.x, node);
  std::ostringstream s;
  s << "node " << node << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ") m";
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const Block& blk = m.blocks[b];
    for (int c = 0; c < blk.num_cells(); ++c) {
      const std::int32_t* conn = blk.nodes_of(c);
      for (int a = 0; a < blk.geometry.nodes; ++a)
        if (conn[a] == node) return s.str() + ", in " + describe_cell(m, static_cast<int>(b), c);
    }
  }
  return s.str();
}

std::string locate_non_finite(const Model& m) {
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* u = node3(m.u, i);
    const double* v = node3(m.v, i);
    bool bad = !std::isfinite(m.T[i]);
    for (int d = 0; d < 3; ++d) bad = bad || !std::isfinite(u[d]) || !std::isfinite(v[d]);
    if (bad) return describe_node(m, i);
  }
  return "no node (the out-of-plane strain DOF)";
}

std::string locate_fastest_node(const Model& m) {
  int best = 0;
  double vmax = -1.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* v = node3(m.v, i);
    const double s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (s > vmax) vmax = s, best = i;
  }
  return describe_node(m, best);
}

std::string describe_limit(const Communicator& comm, const Model& m, const StableStep& local, double global_dt) {
  const bool mine = local.block >= 0 && local.dt == global_dt;
  const std::string text = mine ? describe_cell(m, local.block, local.cell) : std::string("no cell");
  return comm.broadcast_from_lowest(mine, text);
}

std::string describe_point_failure(const Model& m, const MechanicsSums& sums, long step, double time) {
  const Block& b = m.blocks[sums.failed_block];
  const PointInput& in = sums.failed_input;
  std::ostringstream s;
  s << "local Newton did not converge at step " << step << ", t = " << time << " s, "
    << describe_cell(m, sums.failed_block, sums.failed_cell) << ", point " << sums.failed_point
    << " (material of block '" << b.name << "'): T = " << in.temperature << " C, dt = " << in.dt
    << " s, strain = [" << in.strain[0] << ", " << in.strain[1] << ", " << in.strain[2] << ", " << in.strain[3]
    << ", " << in.strain[4] << ", " << in.strain[5] << "]";
  return s.str();
}

}  // namespace meniscus
