// SPDX-License-Identifier: MIT
// results.h5 + results.xdmf: the mesh once, then one group of fields per output step (see docs/output.md).
//
//   /mesh/coordinates       N × 3  float64  m
//   /mesh/connectivity      E × nodes_per_cell  int64, 0-based node rows, gmsh node order
//   /mesh/block_id          E      int32, index into the /mesh attribute block_names
//   /mesh/node_source_id    N      int64, gmsh node tag;  /mesh/cell_source_id  E  int64, gmsh element tag
//   /steps/NNNNNN           attribute time (s); one dataset per field, N or E rows (× components if > 1)
//
// Parallel HDF5 (MPI-IO driver, collective writes). Every rank calls every method with the same field names;
// each writes the rows [first, first + count) of every dataset from its own arrays. By default rank 0 writes
// all rows of its mesh and the other ranks none, which is the right thing for a replicated or serial mesh.
// A parallel run gives every rank the global mesh and its block of rows (OutputPartition::mesh_is_global), so
// that /mesh comes from the global arrays and the step fields are the per-rank blocks of RowRedistribution.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meniscus/io/field_view.hpp"
#include "meniscus/mesh/mesh.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// The slab of global rows this rank writes. count < 0: all rows of the mesh on rank 0, none elsewhere.
struct RowRange {
  std::int64_t first = 0;
  std::int64_t count = -1;
};

/// How this rank's mesh maps to the global output. A rank writes its first nodes.count nodes (owned nodes
/// first) and its first cells.count cells. global_node_ids (one per local node, may include ghosts) renumber
/// the connectivity; empty means local node i is global row nodes.first + i.
/// mesh_is_global: the mesh is the whole global mesh (every rank holds it) and a rank writes its rows
/// [first, first + count) of it; global_node_ids must then be empty, and the ranks' slabs must cover the mesh.
struct OutputPartition {
  RowRange nodes;
  RowRange cells;
  std::span<const std::int64_t> global_node_ids;
  bool mesh_is_global = false;
};

class ResultsWriter {
 public:
  /// Creates `dir` (rank 0) and dir/results.h5, and writes /mesh. Collective. With `continue_after` ≥ 0 and an
  /// existing dir/results.h5 of the same mesh, continues that file instead (a restart in its own folder): the
  /// steps after `continue_after` (s) are removed and new steps are numbered after the ones kept
  /// (results_continue.cpp). Another mesh there is an InputError.
  ResultsWriter(const std::filesystem::path& dir, const Mesh& mesh, const Communicator& comm,
                const OutputPartition& partition = {}, double continue_after = -1.0);
  ~ResultsWriter();  ///< closes if not closed (errors are swallowed: call close() to see them)
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// Writes /steps/NNNNNN (NNNNNN = num_steps() before the call), flushes the file and rewrites results.xdmf, so
  /// that a run stopped at any point can be opened. Collective. A field holds the rows this rank writes or all
  /// rows of its mesh (owned first; with a global mesh, all its rows, of which the slab is written); any other
  /// size, or a repeated / empty / '/'-containing name, throws std::invalid_argument.
  void write_step(double time, std::span<const FieldView> node_fields, std::span<const FieldView> cell_fields);
  /// Closes results.h5 and writes results.xdmf (rank 0). Collective; idempotent.
  void close();

  int num_steps() const { return static_cast<int>(steps_.size()); }
  const std::filesystem::path& directory() const { return dir_; }

  /// What results.xdmf needs to know about a written field.
  struct FieldInfo {
    std::string name;
    int components = 1;
    bool on_cells = false;
  };
  struct StepInfo {
    double time = 0.0;
    std::string group;  ///< "/steps/000000"
    std::vector<FieldInfo> fields;
  };

 private:
  void write_mesh(const Mesh& mesh, std::span<const std::int64_t> global_node_ids);
  /// Reads the steps of the open file up to `keep_until` into steps_ and unlinks the later ones. Collective.
  void continue_existing(double keep_until);
  void write_xdmf() const;

  std::filesystem::path dir_;
  Communicator comm_;
  CellKind kind_;
  std::int64_t local_nodes_ = 0;   ///< nodes of this rank's mesh (owned + ghosts)
  std::int64_t local_cells_ = 0;
  RowRange nodes_, cells_;         ///< this rank's slabs
  /// Row of this rank's mesh where its slab starts: nodes_.first / cells_.first for a global mesh, else 0.
  std::int64_t node_offset_ = 0, cell_offset_ = 0;
  bool global_mesh_ = false;       ///< OutputPartition::mesh_is_global
  std::int64_t global_nodes_ = 0;  ///< rows of the node datasets
  std::int64_t global_cells_ = 0;  ///< rows of the cell datasets
  std::int64_t file_ = -1;      ///< HDF5 file id (hid_t; kept out of this header)
  std::int64_t transfer_ = -1;  ///< HDF5 collective MPI-IO transfer property list
  std::vector<StepInfo> steps_;
};

}  // namespace meniscus
