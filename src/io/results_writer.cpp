// SPDX-License-Identifier: MIT
// results.h5 through the parallel HDF5 C API: every dataset is created collectively with its global size, and
// each rank writes its hyperslab of rows [first, first + count) in one collective H5Dwrite. A rank with no
// rows still takes part with an empty selection, as MPI-IO collective calls require.
#include "meniscus/io/results_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <unordered_set>

#include "meniscus/io/xdmf.hpp"

namespace meniscus {
namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 ≥ 1.10 has 64-bit hid_t");

hid_t check(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
  return id;
}
void check_status(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed", what));
}

/// Closes an HDF5 id of any kind on scope exit.
class Handle {
 public:
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() {
    if (id_ >= 0) H5Idec_ref(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
};

void write_string_attribute(hid_t loc, const char* name, const std::vector<std::string>& values);

/// Creates dataset `name` of global_rows × components (1-D when components == 1) and writes this rank's rows.
/// `center` ("node" | "cell"), if given, is stored as the dataset's attribute of that name (a continued file
/// reads it back; the row count alone is ambiguous when a mesh has as many nodes as cells).
void write_rows(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                std::int64_t global_rows, const RowRange& rows, int components, hid_t transfer,
                const char* center = nullptr) {
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {static_cast<hsize_t>(global_rows), static_cast<hsize_t>(components)};
  const Handle file_space(check(H5Screate_simple(rank, dims, nullptr), "H5Screate_simple"));
  const Handle dataset(check(H5Dcreate2(loc, name.c_str(), file_type, file_space, H5P_DEFAULT, H5P_DEFAULT,
                                        H5P_DEFAULT), name.c_str()));
  const hsize_t start[2] = {static_cast<hsize_t>(rows.first), 0};
  const hsize_t count[2] = {static_cast<hsize_t>(rows.count), static_cast<hsize_t>(components)};
  const Handle mem_space(check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple"));
  if (rows.count > 0) {
    check_status(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr), "hyperslab");
  } else {
    check_status(H5Sselect_none(file_space), "H5Sselect_none");
    check_status(H5Sselect_none(mem_space), "H5Sselect_none");
  }
  static const double dummy = 0.0;  // HDF5 wants a non-null buffer even for an empty selection
  check_status(H5Dwrite(dataset, mem_type, mem_space, file_space, transfer, data ? data : &dummy), name.c_str());
  if (center) write_string_attribute(dataset, "center", {center});
}

void write_scalar_attribute(hid_t loc, const char* name, double value) {
  const Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  const Handle attr(check(H5Acreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), name));
  check_status(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), name);
}

/// A 1-D attribute of variable-length UTF-8 strings (h5py and h5dump read it as a list of str).
void write_string_attribute(hid_t loc, const char* name, const std::vector<std::string>& values) {
  const Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"));
  check_status(H5Tset_size(type, H5T_VARIABLE), "H5Tset_size");
  check_status(H5Tset_cset(type, H5T_CSET_UTF8), "H5Tset_cset");
  const hsize_t n = values.size();
  const Handle space(check(H5Screate_simple(1, &n, nullptr), "H5Screate_simple"));
  const Handle attr(check(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name));
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  check_status(H5Awrite(attr, type, ptrs.data()), name);
}

RowRange resolve(const RowRange& r, std::int64_t local_total, const Communicator& comm) {
  if (r.count >= 0) return r;
  return comm.is_root() ? RowRange{0, local_total} : RowRange{0, 0};
}

/// A field holds either just the rows this rank writes or every local row (owned first, then ghosts).
void check_fields(std::span<const FieldView> fields, std::int64_t rows, std::int64_t local_rows, const char* where,
                  std::unordered_set<std::string>& names) {
  for (const auto& f : fields) {
    const std::string name(f.name);
    if (name.empty() || name.find('/') != std::string::npos || name.find('"') != std::string::npos)
      throw std::invalid_argument(fmt::format("results: bad field name '{}'", name));
    if (!names.insert(name).second) throw std::invalid_argument(fmt::format("results: field '{}' given twice", name));
    const auto n = static_cast<std::int64_t>(f.values.size());
    if (f.components < 1 || (n != rows * f.components && n != local_rows * f.components))
      throw std::invalid_argument(fmt::format("results: {} field '{}' has {} values, expected {} (or {}) rows × {}",
                                              where, name, n, rows, local_rows, f.components));
  }
}

}  // namespace

ResultsWriter::ResultsWriter(const std::filesystem::path& dir, const Mesh& mesh, const Communicator& comm,
                             const OutputPartition& partition, double continue_after)
    : dir_(dir), comm_(comm), kind_(mesh.kind), local_nodes_(mesh.num_nodes()), local_cells_(mesh.num_cells()) {
  nodes_ = resolve(partition.nodes, mesh.num_nodes(), comm_);
  cells_ = resolve(partition.cells, mesh.num_cells(), comm_);
  if (partition.mesh_is_global) {
    global_mesh_ = true;
    node_offset_ = nodes_.first;
    cell_offset_ = cells_.first;
    if (!partition.global_node_ids.empty())
      throw std::invalid_argument("results: a global mesh is already in global numbering (no global_node_ids)");
  }
  if (node_offset_ + nodes_.count > mesh.num_nodes() || cell_offset_ + cells_.count > mesh.num_cells())
    throw std::invalid_argument("results: the partition asks for more rows than the mesh has");
  if (!partition.global_node_ids.empty() && static_cast<int>(partition.global_node_ids.size()) != mesh.num_nodes())
    throw std::invalid_argument("results: global_node_ids must have one entry per mesh node");
  // Exact in a double below 2^53 rows; the Communicator offers only double reductions.
  global_nodes_ = static_cast<std::int64_t>(comm_.sum(static_cast<double>(nodes_.count)));
  global_cells_ = static_cast<std::int64_t>(comm_.sum(static_cast<double>(cells_.count)));
  if (partition.mesh_is_global && (global_nodes_ != mesh.num_nodes() || global_cells_ != mesh.num_cells()))
    throw std::invalid_argument("results: the ranks' slabs do not cover the global mesh");

  if (comm_.is_root()) std::filesystem::create_directories(dir_);
  comm_.barrier();
  const Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"));
  check_status(H5Pset_fapl_mpio(fapl, comm_.raw(), MPI_INFO_NULL), "H5Pset_fapl_mpio");
  const std::string path = (dir_ / "results.h5").string();
  if (continue_after >= 0.0 && std::filesystem::exists(path)) {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    if (file_ < 0) throw std::runtime_error(fmt::format("HDF5: cannot open {} to continue it", path));
    transfer_ = check(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate");
    check_status(H5Pset_dxpl_mpio(transfer_, H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
    continue_existing(continue_after);
    return;
  }
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  if (file_ < 0) throw std::runtime_error(fmt::format("HDF5: cannot create {}", path));
  transfer_ = check(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate");
  check_status(H5Pset_dxpl_mpio(transfer_, H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
  write_mesh(mesh, partition.global_node_ids);
  const Handle steps(check(H5Gcreate2(file_, "steps", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "steps"));
  check_status(H5Fflush(file_, H5F_SCOPE_GLOBAL), "H5Fflush");
}

ResultsWriter::~ResultsWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() explicitly to see the error.
  }
}

void ResultsWriter::write_mesh(const Mesh& mesh, std::span<const std::int64_t> global_node_ids) {
  const Handle g(check(H5Gcreate2(file_, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "mesh"));
  const int npc = nodes_per_cell(mesh.kind);

  // The slab's rows of this rank's mesh start at node_offset_ (non-zero only for a global mesh).
  write_rows(g, "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mesh.coordinates.data() + 3 * node_offset_,
             global_nodes_, nodes_, 3, transfer_);
  write_rows(g, "node_source_id", H5T_STD_I64LE, H5T_NATIVE_INT64, mesh.node_source_ids.data() + node_offset_,
             global_nodes_, nodes_, 1, transfer_);

  // A local mesh numbers its slab's nodes from nodes_.first (or through global_node_ids); a global mesh is
  // already in global numbering.
  const std::int64_t node_shift = global_mesh_ ? 0 : nodes_.first;
  std::vector<std::int64_t> connectivity, source_ids;
  std::vector<std::int32_t> block_ids;
  connectivity.reserve(static_cast<std::size_t>(cells_.count * npc));
  std::int64_t row = 0;  // cell row of this rank's mesh (blocks concatenated)
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    const auto& block = mesh.blocks[b];
    for (int c = 0; c < block.num_cells(mesh.kind); ++c, ++row) {
      if (row < cell_offset_) continue;
      if (static_cast<std::int64_t>(block_ids.size()) == cells_.count) break;
      for (int a = 0; a < npc; ++a) {
        const std::int32_t local = block.cells_to_nodes[c * npc + a];
        connectivity.push_back(global_node_ids.empty() ? node_shift + local : global_node_ids[local]);
      }
      source_ids.push_back(c < static_cast<int>(block.source_ids.size()) ? block.source_ids[c] : -1);
      block_ids.push_back(static_cast<std::int32_t>(b));
    }
  }
  write_rows(g, "connectivity", H5T_STD_I64LE, H5T_NATIVE_INT64, connectivity.data(), global_cells_, cells_, npc,
             transfer_);
  write_rows(g, "block_id", H5T_STD_I32LE, H5T_NATIVE_INT32, block_ids.data(), global_cells_, cells_, 1,
             transfer_);
  write_rows(g, "cell_source_id", H5T_STD_I64LE, H5T_NATIVE_INT64, source_ids.data(), global_cells_, cells_, 1,
             transfer_);

  std::vector<std::string> names;
  for (const auto& b : mesh.blocks) names.push_back(b.name);
  write_string_attribute(g, "block_names", names);
  write_string_attribute(g, "cell_kind", {to_string(mesh.kind)});
  write_scalar_attribute(g, "dimension", mesh.dim());
}

void ResultsWriter::write_step(double time, std::span<const FieldView> node_fields,
                               std::span<const FieldView> cell_fields) {
  if (file_ < 0) throw std::logic_error("results: write_step after close");
  std::unordered_set<std::string> names;
  check_fields(node_fields, nodes_.count, local_nodes_, "node", names);
  check_fields(cell_fields, cells_.count, local_cells_, "cell", names);

  StepInfo step{time, fmt::format("/steps/{:06d}", steps_.size()), {}};
  const Handle g(check(H5Gcreate2(file_, step.group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       step.group.c_str()));
  write_scalar_attribute(g, "time", time);
  // A field of every mesh row holds the slab from the slab's offset; a field of the slab's rows from row 0.
  auto first_value = [](const FieldView& f, std::int64_t slab_rows, std::int64_t offset) {
    const bool whole = static_cast<std::int64_t>(f.values.size()) != slab_rows * f.components;
    return f.values.data() + (whole ? offset * f.components : 0);
  };
  // A 6-component field is also written as six 1-D datasets <name>_xx … <name>_xy (field_view.hpp), which every
  // XDMF reader takes as scalars: ParaView's Xdmf3 readers skip HyperSlab items, meshio cannot read them, and a
  // 6-component attribute would be labelled XX YY ZZ XY YZ XZ, not in our Voigt order.
  std::vector<double> column;
  auto write_field = [&](const FieldView& f, bool on_cells) {
    const std::int64_t rows = on_cells ? cells_.count : nodes_.count, global = on_cells ? global_cells_ : global_nodes_;
    const RowRange& range = on_cells ? cells_ : nodes_;
    const char* center = on_cells ? "cell" : "node";
    const double* first = first_value(f, rows, on_cells ? cell_offset_ : node_offset_);
    write_rows(g, std::string(f.name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, first, global, range, f.components, transfer_,
               center);
    step.fields.push_back({std::string(f.name), f.components, on_cells});
    if (f.components != 6) return;
    const std::vector<std::string> names = component_names(f.name, 6);
    for (int c = 0; c < 6; ++c) {
      column.resize(static_cast<std::size_t>(std::max<std::int64_t>(rows, 0)));
      for (std::int64_t r = 0; r < rows; ++r) column[static_cast<std::size_t>(r)] = first[r * 6 + c];
      write_rows(g, names[c], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, column.data(), global, range, 1, transfer_, center);
    }
  };
  for (const auto& f : node_fields) write_field(f, false);
  for (const auto& f : cell_fields) write_field(f, true);
  check_status(H5Fflush(file_, H5F_SCOPE_GLOBAL), "H5Fflush");
  steps_.push_back(std::move(step));
  write_xdmf();
}

void ResultsWriter::close() {
  if (file_ < 0) return;
  H5Pclose(transfer_);
  const herr_t status = H5Fclose(file_);
  file_ = transfer_ = -1;
  check_status(status, "H5Fclose");
  write_xdmf();
}

void ResultsWriter::write_xdmf() const {
  // An index without steps is never written: ParaView's legacy XDMF reader crashes on an empty collection.
  if (!comm_.is_root() || steps_.empty()) return;
  XdmfMesh mesh{"results.h5", kind_, global_nodes_, global_cells_};
  write_xdmf_file(dir_ / "results.xdmf", mesh, steps_);
}

}  // namespace meniscus
