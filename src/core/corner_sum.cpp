// SPDX-License-Identifier: MIT
#include "meniscus/core/corner_sum.hpp"

#include <algorithm>

namespace meniscus {

CornerGather make_corner_gather(std::span<const std::int32_t> corner_nodes, int num_nodes, int nodes_per_cell,
                                std::span<const std::int64_t> cell_keys) {
  CornerGather g;
  g.nodes_per_cell = nodes_per_cell;
  g.start.assign(static_cast<std::size_t>(num_nodes) + 1, 0);
  for (std::int32_t node : corner_nodes)
    if (node >= 0) ++g.start[node + 1];
  for (int i = 0; i < num_nodes; ++i) g.start[i + 1] += g.start[i];
  g.corner.resize(g.start.back());
  std::vector<std::int32_t> next(g.start.begin(), g.start.end() - 1);
  for (std::size_t s = 0; s < corner_nodes.size(); ++s)
    if (corner_nodes[s] >= 0) g.corner[next[corner_nodes[s]]++] = static_cast<std::int32_t>(s);
  // Slots were filled in cell order; with keys, sort each node's slots by its cells' keys (a cell touches a
  // node once, so keys are unique per node).
  if (!cell_keys.empty()) {
    const auto key = [&](std::int32_t slot) { return cell_keys[slot / nodes_per_cell]; };
    for (int i = 0; i < num_nodes; ++i)
      std::sort(g.corner.begin() + g.start[i], g.corner.begin() + g.start[i + 1],
                [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
  }
  return g;
}

namespace {
template <int C>
inline void add_at(const CornerGather& g, const double* corner, double* nodal, int stride, int i) {
  const std::int32_t* start = g.start.data();
  const std::int32_t* slot = g.corner.data();
  {
    double s[C];
    for (int c = 0; c < C; ++c) s[c] = nodal[static_cast<std::size_t>(i) * stride + c];
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k)
      for (int c = 0; c < C; ++c) s[c] += corner[static_cast<std::size_t>(slot[k]) * C + c];
    for (int c = 0; c < C; ++c) nodal[static_cast<std::size_t>(i) * stride + c] = s[c];
  }
}

template <int C>
void add_corners_fixed(const CornerGather& g, const double* corner, double* nodal, int stride,
                       std::span<const std::int32_t> nodes) {
  if (nodes.empty()) {
    const int n = static_cast<int>(g.start.size()) - 1;
    for (int i = 0; i < n; ++i) add_at<C>(g, corner, nodal, stride, i);
  } else {
    for (std::int32_t i : nodes) add_at<C>(g, corner, nodal, stride, i);
  }
}
}  // namespace

void add_corners(const CornerGather& g, const double* corner, int comps, double* nodal, int stride,
                 std::span<const std::int32_t> nodes) {
  switch (comps) {
    case 1: add_corners_fixed<1>(g, corner, nodal, stride, nodes); break;
    case 2: add_corners_fixed<2>(g, corner, nodal, stride, nodes); break;
    default: add_corners_fixed<3>(g, corner, nodal, stride, nodes); break;
  }
}

}  // namespace meniscus
