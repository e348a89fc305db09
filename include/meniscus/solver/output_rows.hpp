// SPDX-License-Identifier: MIT
// Fields of this rank's model in the global numbering of the results: each rank's block of rows (its slab of
// results.h5, written without a gather), or the whole field on rank 0 (probes sample whole fields).
#pragma once
#include <vector>

#include "meniscus/mesh/mesh.hpp"
#include "meniscus/parallel/communicator.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/parallel/row_blocks.hpp"

namespace meniscus {

class OutputRows {
 public:
  /// The plans that move owned node rows and cell rows to this rank's output blocks. Collective; once per
  /// partition.
  void plan(const Communicator& comm, const Distribution& dist, const Mesh& mesh);
  /// This rank's block of a nodal field (owned rows) or a cell field, in global numbering. Collective.
  std::vector<double> node_field(const std::vector<double>& local, int components) const;
  std::vector<double> cell_field(const std::vector<double>& local, int components) const;
  RowBlock node_block() const { return node_rows_.block(); }
  RowBlock cell_block() const { return cell_rows_.block(); }

 private:
  RowRedistribution node_rows_, cell_rows_;
};

/// The whole nodal (owned rows) or cell field on rank 0 in global numbering; other ranks get an empty vector.
/// Collective.
std::vector<double> gather_node_field(const Communicator& comm, const Distribution& dist, const Mesh& mesh,
                                      const std::vector<double>& local, int components);
std::vector<double> gather_cell_field(const Communicator& comm, const Distribution& dist, const Mesh& mesh,
                                      const std::vector<double>& local, int components);

}  // namespace meniscus
