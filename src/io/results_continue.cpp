// SPDX-License-Identifier: MIT
// Continuing an existing run's results (a restart in its own folder): the mesh must be the folder's, the steps up
// to the restart time are kept in order and the later ones dropped, so that the continued run numbers its steps
// after them and results.h5 and results.xdmf index the whole history.
//
// Every rank reads the same small files on its own (serial HDF5, read only): the index for the step names, then
// each step's own data/NNNNNN.h5 for its time and fields. Rank 0 then rewrites the index through its temporary
// file (results_writer.cpp), and only after that removes the files of the dropped steps, so that a kill at any
// moment leaves an index whose every link resolves.
#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "meniscus/core/error.hpp"
#include "meniscus/io/results_writer.hpp"

namespace meniscus {
namespace {

/// An HDF5 id closed on scope exit.
class Id {
 public:
  explicit Id(hid_t id) : id_(id) {}
  ~Id() {
    if (id_ >= 0) H5Idec_ref(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
};

std::vector<hsize_t> dims_of(hid_t dataset) {
  const Id space(H5Dget_space(dataset));
  const int rank = space.ok() ? H5Sget_simple_extent_ndims(space) : 0;
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
  return d;
}

std::vector<std::string> members(hid_t group) {
  H5G_info_t info{};
  if (H5Gget_info(group, &info) < 0) return {};
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) continue;
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), static_cast<std::size_t>(n) + 1,
                       H5P_DEFAULT);
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The "center" string attribute of a step dataset ("node" | "cell"), or "" for files without it.
std::string center_of(hid_t dataset) {
  if (H5Aexists(dataset, "center") <= 0) return {};
  const Id attr(H5Aopen(dataset, "center", H5P_DEFAULT));
  const Id type(H5Aget_type(attr));
  if (!type.ok() || H5Tis_variable_str(type) != 0) return {};
  std::string value(H5Tget_size(type), '\0');
  if (H5Aread(attr, type, value.data()) < 0) return {};
  value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
  return value;
}

/// HDF5's own error printing off while we probe files that may be damaged or of another run.
class Quiet {
 public:
  Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace

void ResultsWriter::continue_existing(double keep_until) {
  const Quiet quiet;
  const std::string index = (dir_ / "results.h5").string();
  const std::filesystem::path data = dir_ / "data";
  std::vector<std::string> names;
  {
    const Id file(H5Fopen(index.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file.ok()) throw InputError(fmt::format("{}: not a Meniscus results file (HDF5 cannot open it)", index));
    const Id coords(H5Dopen2(file, "/mesh/coordinates", H5P_DEFAULT));
    const Id conn(H5Dopen2(file, "/mesh/connectivity", H5P_DEFAULT));
    if (!coords.ok() || !conn.ok()) throw InputError(fmt::format("{}: not a Meniscus results file (no /mesh)", index));
    const auto n = dims_of(coords), c = dims_of(conn);
    if (n.empty() || c.empty() || static_cast<std::int64_t>(n[0]) != global_nodes_ ||
        static_cast<std::int64_t>(c[0]) != global_cells_)
      throw InputError(fmt::format("{}: holds a mesh of {} nodes and {} cells, this run's has {} and {}: continue it "
                                   "with the run that wrote it, or write the restart to a new folder",
                                   index, n.empty() ? 0 : n[0], c.empty() ? 0 : c[0], global_nodes_, global_cells_));
    const Id steps(H5Gopen2(file, "/steps", H5P_DEFAULT));
    if (!steps.ok()) throw InputError(fmt::format("{}: not a Meniscus results file (no /steps)", index));
    names = members(steps);
  }
  for (const std::string& name : names) {
    const std::string path = (data / (name + ".h5")).string();
    const Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    const Id root(file.ok() ? H5Gopen2(file, "/", H5P_DEFAULT) : -1);
    double time = 0.0;
    const Id attr(root.ok() ? H5Aopen(root, "time", H5P_DEFAULT) : -1);
    if (!attr.ok() || H5Aread(attr, H5T_NATIVE_DOUBLE, &time) < 0)
      throw InputError(fmt::format("{}: step {} of {} cannot be read", path, name, index));
    if (time > keep_until * (1.0 + 1e-12) + 1e-300) break;  // outputs are in time order: the rest are later
    StepInfo step{time, "/steps/" + name, "data/" + name + ".h5", {}};
    for (const std::string& field : members(root)) {
      const Id d(H5Dopen2(root, field.c_str(), H5P_DEFAULT));
      const auto dims = dims_of(d);
      if (dims.empty()) continue;
      const std::string center = center_of(d);
      const int comps = dims.size() > 1 ? static_cast<int>(dims[1]) : 1;
      const bool on_cells = center.empty() ? static_cast<std::int64_t>(dims[0]) == global_cells_ &&
                                                 global_cells_ != global_nodes_
                                           : center == "cell";
      step.fields.push_back({field, comps, on_cells});
    }
    // The 1-D copies of a 6-component field's columns are written with it, not as fields of their own.
    std::vector<std::string> copies;
    for (const FieldInfo& f : step.fields)
      if (f.components == 6)
        for (const std::string& c : component_names(f.name, 6)) copies.push_back(c);
    std::erase_if(step.fields, [&](const FieldInfo& f) {
      return f.components == 1 && std::find(copies.begin(), copies.end(), f.name) != copies.end();
    });
    steps_.push_back(std::move(step));
  }
  // The kept steps are numbered 000000 … k−1 (outputs are written in time order); new ones follow.
  for (std::size_t i = 0; i < steps_.size(); ++i)
    if (steps_[i].group != fmt::format("/steps/{:06d}", i))
      throw InputError(fmt::format("{}: its steps are not numbered 000000, 000001, ... in time order", index));
  comm_.barrier();  // every rank has read the old index before rank 0 replaces it
  write_index();
  if (comm_.is_root()) {  // the dropped steps' files, now that no index names them
    static const std::regex step_file(R"(([0-9]{6})\.h5(\.tmp)?)");
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(data, ec)) {
      std::smatch m;
      const std::string file = e.path().filename().string();
      if (std::regex_match(file, m, step_file) && std::stoul(m[1].str()) >= steps_.size())
        std::filesystem::remove(e.path(), ec);
    }
  }
  write_xdmf();
}

}  // namespace meniscus
