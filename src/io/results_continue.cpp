// SPDX-License-Identifier: MIT
// Continuing an existing results.h5 (a restart in its own folder): the mesh must be the file's, the steps up to
// the restart time are kept in order and the later ones unlinked, so that the continued run numbers its steps
// after them and results.xdmf indexes the whole history. Every rank makes the same calls (HDF5 metadata changes
// are collective under MPI-IO).
#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "meniscus/core/error.hpp"
#include "meniscus/io/results_writer.hpp"

namespace meniscus {
namespace {

std::vector<hsize_t> dims_of(hid_t dataset) {
  const hid_t space = H5Dget_space(dataset);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  return d;
}

std::vector<std::string> members(hid_t group) {
  H5G_info_t info{};
  if (H5Gget_info(group, &info) < 0) throw std::runtime_error("HDF5: H5Gget_info failed");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), static_cast<std::size_t>(n) + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// The "center" string attribute a step dataset carries ("node" | "cell"), or "" for files without it.
std::string center_of(hid_t dataset) {
  if (H5Aexists(dataset, "center") <= 0) return {};
  const hid_t attr = H5Aopen(dataset, "center", H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  std::string value;
  if (H5Tis_variable_str(type) > 0) {
    char* text[1] = {nullptr};
    const hid_t space = H5Aget_space(attr);
    if (H5Aread(attr, type, text) >= 0 && text[0]) value = text[0];
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, text);
    H5Sclose(space);
  }
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

}  // namespace

void ResultsWriter::continue_existing(double keep_until) {
  const std::string path = (dir_ / "results.h5").string();
  {
    const hid_t coords = H5Dopen2(file_, "/mesh/coordinates", H5P_DEFAULT);
    const hid_t conn = H5Dopen2(file_, "/mesh/connectivity", H5P_DEFAULT);
    if (coords < 0 || conn < 0) throw InputError(fmt::format("{}: not a Meniscus results file (no /mesh)", path));
    const auto n = dims_of(coords), c = dims_of(conn);
    H5Dclose(coords);
    H5Dclose(conn);
    if (n.empty() || c.empty() || static_cast<std::int64_t>(n[0]) != global_nodes_ ||
        static_cast<std::int64_t>(c[0]) != global_cells_)
      throw InputError(fmt::format("{}: holds a mesh of {} nodes and {} cells, this run's has {} and {}: continue it "
                                   "with the run that wrote it, or write the restart to a new folder",
                                   path, n.empty() ? 0 : n[0], c.empty() ? 0 : c[0], global_nodes_, global_cells_));
  }
  const hid_t steps = H5Gopen2(file_, "/steps", H5P_DEFAULT);
  if (steps < 0) throw InputError(fmt::format("{}: not a Meniscus results file (no /steps)", path));
  for (const std::string& name : members(steps)) {
    const hid_t g = H5Gopen2(steps, name.c_str(), H5P_DEFAULT);
    double time = 0.0;
    const hid_t attr = H5Aopen(g, "time", H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_DOUBLE, &time);
    H5Aclose(attr);
    if (time > keep_until * (1.0 + 1e-12) + 1e-300) {
      H5Gclose(g);
      if (H5Ldelete(steps, name.c_str(), H5P_DEFAULT) < 0)
        throw std::runtime_error(fmt::format("HDF5: cannot remove /steps/{} from {}", name, path));
      continue;
    }
    StepInfo step{time, "/steps/" + name, {}};
    for (const std::string& field : members(g)) {
      const hid_t d = H5Dopen2(g, field.c_str(), H5P_DEFAULT);
      const auto dims = dims_of(d);
      const std::string center = center_of(d);
      H5Dclose(d);
      const int comps = dims.size() > 1 ? static_cast<int>(dims[1]) : 1;
      const bool on_cells = center.empty() ? static_cast<std::int64_t>(dims[0]) == global_cells_ &&
                                                 global_cells_ != global_nodes_
                                           : center == "cell";
      step.fields.push_back({field, comps, on_cells});
    }
    H5Gclose(g);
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
  H5Gclose(steps);
  // The kept steps are numbered 000000 … k−1 (outputs are written in time order); new ones follow.
  for (std::size_t i = 0; i < steps_.size(); ++i)
    if (steps_[i].group != fmt::format("/steps/{:06d}", i))
      throw InputError(fmt::format("{}: its steps are not numbered 000000, 000001, ... in time order", path));
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("HDF5: H5Fflush failed");
}

}  // namespace meniscus
