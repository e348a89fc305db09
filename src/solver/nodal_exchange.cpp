// SPDX-License-Identifier: MIT
#include "meniscus/solver/nodal_exchange.hpp"

namespace meniscus {
namespace {

/// Per cell (model numbering), 1 where some node is flagged.
std::vector<std::uint8_t> flag_cells(const Model& m, const std::vector<std::uint8_t>& nodes) {
  std::vector<std::uint8_t> cells(m.num_cells, 0);
  for (const Block& b : m.blocks)
    for (int c = 0; c < b.num_cells(); ++c) {
      const std::int32_t* conn = b.nodes_of(c);
      for (int a = 0; a < b.geometry.nodes; ++a)
        if (nodes[conn[a]]) cells[b.first_cell + c] = 1;
    }
  return cells;
}

}  // namespace

NodalExchange::NodalExchange(const Model& m, NodalSum sum, bool partitioned)
    : sum_(std::move(sum)), partitioned_(partitioned) {
  if (partitioned_) {
    interface_nodes_ = sum_.interface_flags();
    interface_cells_ = flag_cells(m, interface_nodes_);
  }
  all_nodes_.assign(m.num_nodes, 1);
  all_cells_.assign(m.num_cells, 1);
  corners_.assign(static_cast<std::size_t>(m.num_cells) * m.nodes_per_cell() * NodalSum::max_components, 0.0);
}

NodalSink NodalExchange::sink(double* nodal, int stride) {
  if (every_node_) return NodalSink(nodal, stride, all_nodes_.data(), all_cells_.data(), corners_.data());
  if (partitioned_) return NodalSink(nodal, stride, interface_nodes_.data(), interface_cells_.data(), corners_.data());
  return NodalSink::direct(nodal, stride);
}

void NodalExchange::gather_every_node(bool on) { every_node_ = on; }

void NodalExchange::begin(double* nodal, int comps, int stride) {
  if (gathering()) sum_.begin(corners_.data(), nodal, comps, stride);
}

void NodalExchange::finish(double* nodal, int comps, int stride) {
  if (gathering())
    sum_.finish(corners_.data(), nodal, comps, stride, every_node_ ? NodalSum::Scope::all : NodalSum::Scope::interface);
}

}  // namespace meniscus
