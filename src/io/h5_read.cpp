// SPDX-License-Identifier: MIT
// Serial HDF5 reads (the default sec2 driver; the file must be closed by its writer).
#include "meniscus/io/h5_read.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace meniscus {
namespace {

class Handle {
 public:
  Handle(hid_t id, const std::filesystem::path& file, const std::string& what) : id_(id) {
    if (id_ < 0) throw std::runtime_error(fmt::format("{}: cannot open {}", file.string(), what));
  }
  ~Handle() { H5Idec_ref(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
};

Handle open_file(const std::filesystem::path& file) {
  return Handle(H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "the file");
}

}  // namespace

H5Array read_dataset(const std::filesystem::path& file, const std::string& path) {
  const Handle f = open_file(file);
  const Handle d(H5Dopen2(f, path.c_str(), H5P_DEFAULT), file, "dataset " + path);
  const Handle space(H5Dget_space(d), file, "the dataspace of " + path);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Array out;
  std::size_t n = 1;
  for (hsize_t x : dims) {
    out.dims.push_back(static_cast<std::size_t>(x));
    n *= static_cast<std::size_t>(x);
  }
  out.values.resize(n);
  if (n > 0 && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0)
    throw std::runtime_error(fmt::format("{}: cannot read {} as numbers", file.string(), path));
  return out;
}

double read_attribute(const std::filesystem::path& file, const std::string& object, const std::string& name) {
  const Handle f = open_file(file);
  const Handle a(H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), file,
                 "attribute " + object + "@" + name);
  double value = 0.0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &value) < 0)
    throw std::runtime_error(fmt::format("{}: cannot read attribute {}@{}", file.string(), object, name));
  return value;
}

std::vector<std::string> read_string_attribute(const std::filesystem::path& file, const std::string& object,
                                               const std::string& name) {
  const Handle f = open_file(file);
  const Handle a(H5Aopen_by_name(f, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), file,
                 "attribute " + object + "@" + name);
  const Handle space(H5Aget_space(a), file, "the dataspace of " + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const Handle type(H5Aget_type(a), file, "the type of " + name);  // read in the stored character set
  std::vector<char*> raw(static_cast<std::size_t>(n), nullptr);
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) <= 0 || H5Aread(a, type, raw.data()) < 0)
    throw std::runtime_error(fmt::format("{}: attribute {}@{} is not a variable-length string", file.string(),
                                         object, name));
  std::vector<std::string> out(raw.begin(), raw.end());
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  return out;
}

std::vector<std::string> list_group(const std::filesystem::path& file, const std::string& group) {
  const Handle f = open_file(file);
  const Handle g(H5Gopen2(f, group.c_str(), H5P_DEFAULT), file, "group " + group);
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace meniscus
