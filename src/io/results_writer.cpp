// SPDX-License-Identifier: MIT
// results.h5 through the parallel HDF5 C API: every dataset is created collectively with its global size, and
// each rank writes its hyperslab of rows [first, first + count) in one collective H5Dwrite. A rank with no
// rows still takes part with an empty selection, as MPI-IO collective calls require. The mesh and each output
// step go to files of their own under data/, closed before the index results.h5 that links them is renamed into
// place (results_writer.hpp says why).
#include "meniscus/io/results_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <type_traits>
#include <unordered_set>

#include "meniscus/core/error.hpp"
#include "meniscus/io/durable_file.hpp"
#include "meniscus/io/xdmf.hpp"

namespace meniscus {
namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 ≥ 1.10 has 64-bit hid_t");

/// The innermost entries of HDF5's error stack: where the library says what the file system or MPI-IO refused.
std::string hdf5_reason() {
  std::vector<std::string> descs;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
        if (e->desc && *e->desc) static_cast<std::vector<std::string>*>(data)->push_back(e->desc);
        return 0;
      },
      &descs);
  std::string out;
  for (std::size_t k = descs.size() > 2 ? descs.size() - 2 : 0; k < descs.size(); ++k) out += (out.empty() ? "" : "; ") + descs[k];
  return out;
}

/// A collective write under way on several ranks (set by CollectiveWrite). A failure there must end the job where
/// it happens: unwinding would close the file, and H5Fclose is collective while the other ranks wait in another
/// collective call (seen as a hang with a full disk on two ranks: one rank in H5Fclose, the other in H5Dwrite).
struct CollectiveWriteContext {
  const Communicator* comm;
  std::filesystem::path file, folder;
};
const CollectiveWriteContext* collective_write = nullptr;

class CollectiveWrite {
 public:
  CollectiveWrite(const Communicator& comm, std::filesystem::path file, std::filesystem::path folder)
      : context_{&comm, std::move(file), std::move(folder)} {
    if (comm.size() > 1) collective_write = &context_;
  }
  ~CollectiveWrite() { collective_write = nullptr; }
  CollectiveWrite(const CollectiveWrite&) = delete;
  CollectiveWrite& operator=(const CollectiveWrite&) = delete;

 private:
  CollectiveWriteContext context_;
};

/// An HDF5 call failed: OutputError with HDF5's innermost reason and errno when it is one a write can meet (a full
/// disk is an errno that HDF5 itself may not report; other errno values may be left over from calls that did not
/// fail). Inside a collective write on several ranks, the job ends here instead (exit status 4).
[[noreturn]] void hdf5_failed(const char* what) {
  const int err = errno;
  const bool io = err == ENOSPC || err == EFBIG || err == EDQUOT || err == EIO || err == EROFS || err == EACCES;
  const std::string reason = hdf5_reason();
  const std::string message = fmt::format("HDF5: {} failed{}{}", what, reason.empty() ? "" : " (" + reason + ")",
                                          io ? fmt::format(": {}", std::strerror(err)) : "");
  if (const CollectiveWriteContext* c = collective_write) {
    std::fprintf(stderr, "meniscus: output error on rank %d: cannot write %s: %s; %s\nmeniscus: ending the job (exit status %d)\n",
                 c->comm->rank(), c->file.c_str(), message.c_str(), describe_free_space(c->folder).c_str(),
                 exit_output_error);
    std::fflush(stderr);
    c->comm->abort(exit_output_error);
  }
  throw OutputError(message);
}

hid_t check(hid_t id, const char* what) {
  if (id < 0) hdf5_failed(what);
  return id;
}
void check_status(herr_t status, const char* what) {
  if (status < 0) hdf5_failed(what);
}

/// HDF5 prints its error stack to stderr by default; the OutputError says what failed, so it is silenced while
/// the writer works.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    errno = 0;
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

constexpr const char* data_folder = "data";
std::string step_name(std::size_t k) { return fmt::format("{:06d}", k); }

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

/// One output file. On several ranks it is written collectively with the MPI-IO driver (a failure there ends the
/// job: CollectiveWrite). On one rank it is built in memory (the core driver) and written by write_file_atomically
/// on close: a full disk is then a clean OutputError, where a failed H5Fclose would leave a half-closed file that
/// HDF5 trips over at exit (a crash seen at MPI_Finalize), and the file appears whole or not at all.
class OutputFile {
 public:
  OutputFile(const std::filesystem::path& path, const Communicator& comm) : path_(path) {
    const Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"));
    in_memory_ = comm.size() == 1;
    if (in_memory_)
      check_status(H5Pset_fapl_core(fapl, 1 << 20, /*backing_store=*/0), "H5Pset_fapl_core");
    else
      check_status(H5Pset_fapl_mpio(fapl, comm.raw(), MPI_INFO_NULL), "H5Pset_fapl_mpio");
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (id_ < 0) hdf5_failed(fmt::format("creating {}", path.string()).c_str());
    if (in_memory_) return;
    transfer_ = H5Pcreate(H5P_DATASET_XFER);
    if (transfer_ < 0 || H5Pset_dxpl_mpio(transfer_, H5FD_MPIO_COLLECTIVE) < 0) hdf5_failed("H5Pset_dxpl_mpio");
  }
  ~OutputFile() {
    if (id_ >= 0) H5Fclose(id_);
    if (transfer_ >= 0) H5Pclose(transfer_);
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Flushes and closes (one rank: writes the image); a failure is reported like any other write.
  void close() {
    std::string image;
    const herr_t flushed = H5Fflush(id_, H5F_SCOPE_GLOBAL);
    if (in_memory_ && flushed >= 0) {
      const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
      if (size > 0) image.resize(static_cast<std::size_t>(size));
      if (size <= 0 || H5Fget_file_image(id_, image.data(), image.size()) != size) hdf5_failed("H5Fget_file_image");
    }
    const herr_t closed = H5Fclose(id_);
    id_ = -1;
    if (flushed < 0 || closed < 0) hdf5_failed(fmt::format("closing {}", path_.string()).c_str());
    if (in_memory_) write_file_atomically(path_, image);
  }
  hid_t id() const { return id_; }
  hid_t transfer() const { return in_memory_ ? H5P_DEFAULT : transfer_; }

 private:
  std::filesystem::path path_;
  bool in_memory_ = false;
  hid_t id_ = -1, transfer_ = -1;
};

void write_fixed_string_attribute(hid_t loc, const char* name, const std::string& value);

/// Creates dataset `name` of global_rows × components (1-D when components == 1) and writes this rank's rows.
/// `center` ("node" | "cell"), if given, is stored as the dataset's attribute of that name (a continued run reads
/// it back; the row count alone is ambiguous when a mesh has as many nodes as cells).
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
  if (center) write_fixed_string_attribute(dataset, "center", center);
}

void write_scalar_attribute(hid_t loc, const char* name, double value) {
  const Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  const Handle attr(check(H5Acreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), name));
  check_status(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), name);
}

/// A scalar fixed-length string attribute: stored in the object header itself, so that it reads the same through
/// the index's external links as in its own file (a variable-length one lives in the file's global heap).
void write_fixed_string_attribute(hid_t loc, const char* name, const std::string& value) {
  const Handle type(check(H5Tcopy(H5T_C_S1), "H5Tcopy"));
  check_status(H5Tset_size(type, value.size()), "H5Tset_size");
  const Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"));
  const Handle attr(check(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name));
  check_status(H5Awrite(attr, type, value.data()), name);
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
  for (const auto& b : mesh.blocks) block_names_.push_back(b.name);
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

  // A restart in its own folder continues the results there (results_continue.cpp).
  if (continue_after >= 0.0 && std::filesystem::exists(dir_ / "results.h5")) {
    continue_existing(continue_after);
    return;
  }
  // The folders, and no stale index or step file of an earlier run in the same folder (a later output of that
  // run would otherwise sit next to ours, unlinked but confusing).
  std::string problem;
  if (comm_.is_root()) {
    try {
      std::filesystem::create_directories(dir_ / data_folder);
      std::filesystem::remove(dir_ / "results.h5");
      static const std::regex ours(R"([0-9]{6}\.h5|mesh\.h5|[0-9]{6}\.h5\.tmp)");
      for (const auto& e : std::filesystem::directory_iterator(dir_ / data_folder))
        if (std::regex_match(e.path().filename().string(), ours)) std::filesystem::remove(e.path());
    } catch (const std::filesystem::filesystem_error& e) {
      problem = fmt::format("cannot prepare the output folder {}: {}", dir_.string(), e.code().message());
    }
  }
  const std::string message = comm_.broadcast_from_lowest(!problem.empty(), problem);
  if (!message.empty()) throw OutputError(message);

  const std::filesystem::path mesh_file = dir_ / data_folder / "mesh.h5";
  try {
    const QuietHdf5 quiet;
    const CollectiveWrite section(comm_, mesh_file, dir_);
    OutputFile file(mesh_file, comm_);
    write_mesh(file.id(), file.transfer(), mesh, partition.global_node_ids);
    file.close();
  } catch (const OutputError& e) {
    fail_collective(fmt::format("cannot write {}: {}; {}", mesh_file.string(), e.what(), describe_free_space(dir_)));
  }
  write_index();
}

ResultsWriter::~ResultsWriter() = default;

void ResultsWriter::fail_collective(const std::string& message) const {
  if (comm_.size() == 1) throw OutputError(message);
  std::fprintf(stderr, "meniscus: output error on rank %d: %s\nmeniscus: ending the job (exit status %d)\n",
               comm_.rank(), message.c_str(), exit_output_error);
  std::fflush(stderr);
  comm_.abort(exit_output_error);
}

void ResultsWriter::write_mesh(hid_t file, hid_t transfer, const Mesh& mesh,
                               std::span<const std::int64_t> global_node_ids) {
  const Handle g(check(H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "mesh"));
  const int npc = nodes_per_cell(mesh.kind);

  // The slab's rows of this rank's mesh start at node_offset_ (non-zero only for a global mesh).
  write_rows(g, "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mesh.coordinates.data() + 3 * node_offset_,
             global_nodes_, nodes_, 3, transfer);
  write_rows(g, "node_source_id", H5T_STD_I64LE, H5T_NATIVE_INT64, mesh.node_source_ids.data() + node_offset_,
             global_nodes_, nodes_, 1, transfer);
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
             transfer);
  write_rows(g, "block_id", H5T_STD_I32LE, H5T_NATIVE_INT32, block_ids.data(), global_cells_, cells_, 1,
             transfer);
  write_rows(g, "cell_source_id", H5T_STD_I64LE, H5T_NATIVE_INT64, source_ids.data(), global_cells_, cells_, 1,
             transfer);

  write_mesh_attributes(g);
}

void ResultsWriter::write_mesh_attributes(hid_t group) const {
  write_string_attribute(group, "block_names", block_names_);
  write_string_attribute(group, "cell_kind", {to_string(kind_)});
  write_scalar_attribute(group, "dimension", dimension(kind_));
}

void ResultsWriter::write_step(double time, std::span<const FieldView> node_fields,
                               std::span<const FieldView> cell_fields) {
  if (closed_) throw std::logic_error("results: write_step after close");
  std::unordered_set<std::string> names;
  check_fields(node_fields, nodes_.count, local_nodes_, "node", names);
  check_fields(cell_fields, cells_.count, local_cells_, "cell", names);

  const std::string name = step_name(steps_.size());
  StepInfo step{time, "/steps/" + name, fmt::format("{}/{}.h5", data_folder, name), {}};
  const std::filesystem::path file_name = dir_ / data_folder / (name + ".h5");
  // A field of every mesh row holds the slab from the slab's offset; a field of the slab's rows from row 0.
  auto first_value = [](const FieldView& f, std::int64_t slab_rows, std::int64_t offset) {
    const bool whole = static_cast<std::int64_t>(f.values.size()) != slab_rows * f.components;
    return f.values.data() + (whole ? offset * f.components : 0);
  };
  try {
    const QuietHdf5 quiet;
    const CollectiveWrite section(comm_, file_name, dir_);
    OutputFile file(file_name, comm_);
    {  // the root group closed before the file (the MPI-IO driver refuses to close a file with open objects)
      const Handle root(check(H5Gopen2(file.id(), "/", H5P_DEFAULT), "H5Gopen2"));
      write_scalar_attribute(root, "time", time);
      // A 6-component field is also written as six 1-D datasets <name>_xx … <name>_xy (field_view.hpp), which
      // every XDMF reader takes as scalars: ParaView's Xdmf3 readers skip HyperSlab items, meshio cannot read
      // them, and a 6-component attribute would be labelled XX YY ZZ XY YZ XZ, not in our Voigt order.
      std::vector<double> column;
      auto write_field = [&](const FieldView& f, bool on_cells) {
        const std::int64_t rows = on_cells ? cells_.count : nodes_.count;
        const std::int64_t global = on_cells ? global_cells_ : global_nodes_;
        const RowRange& range = on_cells ? cells_ : nodes_;
        const char* center = on_cells ? "cell" : "node";
        const double* first = first_value(f, rows, on_cells ? cell_offset_ : node_offset_);
        write_rows(root, std::string(f.name), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, first, global, range, f.components,
                   file.transfer(), center);
        step.fields.push_back({std::string(f.name), f.components, on_cells});
        if (f.components != 6) return;
        const std::vector<std::string> names = component_names(f.name, 6);
        for (int c = 0; c < 6; ++c) {
          column.resize(static_cast<std::size_t>(std::max<std::int64_t>(rows, 0)));
          for (std::int64_t r = 0; r < rows; ++r) column[static_cast<std::size_t>(r)] = first[r * 6 + c];
          write_rows(root, names[c], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, column.data(), global, range, 1,
                     file.transfer(), center);
        }
      };
      for (const auto& f : node_fields) write_field(f, false);
      for (const auto& f : cell_fields) write_field(f, true);
    }
    file.close();
  } catch (const OutputError& e) {
    fail_collective(fmt::format("cannot write {}: {}; {}", file_name.string(), e.what(), describe_free_space(dir_)));
  }
  steps_.push_back(std::move(step));
  write_index();
  write_xdmf();
}

void ResultsWriter::write_index() const {
  std::string problem;
  if (comm_.is_root()) {
    const std::filesystem::path index = dir_ / "results.h5";
    try {
      const QuietHdf5 quiet;
      // The step files first: on a power cut the index must not name data the disk never received.
      const std::string newest = steps_.empty() ? std::string("mesh") : step_name(steps_.size() - 1);
      sync_file(dir_ / data_folder / (newest + ".h5"));
      // Built in memory (the core driver, no backing file) and written by us: HDF5 never meets a full disk here,
      // where a failed H5Fclose would leave a half-closed file for the library to trip over at exit.
      const Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"));
      check_status(H5Pset_fapl_core(fapl, 64 * 1024, /*backing_store=*/0), "H5Pset_fapl_core");
      const Handle f(check(H5Fcreate("results.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "creating the index"));
      {
        // /mesh is a group here, holding the attributes (variable-length strings cannot be read through an
        // external link in HDF5 1.10: their global heap is looked up in the linking file) and links to the datasets.
        const Handle mesh(check(H5Gcreate2(f, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "mesh"));
        for (const char* d : {"coordinates", "node_source_id", "connectivity", "block_id", "cell_source_id"})
          check_status(H5Lcreate_external("data/mesh.h5", fmt::format("/mesh/{}", d).c_str(), mesh, d, H5P_DEFAULT,
                                          H5P_DEFAULT), "/mesh link");
        write_mesh_attributes(mesh);
        const Handle g(check(H5Gcreate2(f, "steps", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "steps"));
        for (std::size_t k = 0; k < steps_.size(); ++k) {
          const std::string name = step_name(k), target = fmt::format("{}/{}.h5", data_folder, name);
          check_status(H5Lcreate_external(target.c_str(), "/", g, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                       "step link");
        }
      }
      check_status(H5Fflush(f, H5F_SCOPE_GLOBAL), "H5Fflush");
      const ssize_t size = H5Fget_file_image(f, nullptr, 0);
      if (size <= 0) hdf5_failed("H5Fget_file_image");
      std::string image(static_cast<std::size_t>(size), '\0');
      if (H5Fget_file_image(f, image.data(), image.size()) != size) hdf5_failed("H5Fget_file_image");
      write_file_atomically(index, image);
    } catch (const std::exception& e) {
      problem = fmt::format("cannot write {}: {}", index.string(), e.what());
      if (problem.find(" free on the file system") == std::string::npos) problem += "; " + describe_free_space(dir_);
    }
  }
  // Only rank 0 wrote: every rank learns whether it could, and all throw together (no collective is pending).
  const std::string message = comm_.broadcast_from_lowest(!problem.empty(), problem);
  if (!message.empty()) throw OutputError(message);
}

void ResultsWriter::close() { closed_ = true; }

void ResultsWriter::write_xdmf() const {
  // An index without steps is never written: ParaView's legacy XDMF reader crashes on an empty collection.
  if (steps_.empty()) return;
  std::string problem;
  if (comm_.is_root()) {
    try {
      XdmfMesh mesh{fmt::format("{}/mesh.h5", data_folder), kind_, global_nodes_, global_cells_};
      write_xdmf_file(dir_ / "results.xdmf", mesh, steps_);
    } catch (const std::exception& e) {
      problem = e.what();
    }
  }
  const std::string message = comm_.broadcast_from_lowest(!problem.empty(), problem);
  if (!message.empty()) throw OutputError(message);
}

}  // namespace meniscus
