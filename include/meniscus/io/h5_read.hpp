// SPDX-License-Identifier: MIT
// Small serial readers for results.h5, for tests and post-processing (not for restart).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace meniscus {

struct H5Array {
  std::vector<double> values;     ///< row-major, converted to double whatever the stored type
  std::vector<std::size_t> dims;  ///< e.g. {N, 3}
};

/// Reads a whole numeric dataset ("/steps/000001/temperature"). Throws std::runtime_error naming file and path.
H5Array read_dataset(const std::filesystem::path& file, const std::string& path);
/// A numeric scalar attribute (e.g. the `time` of "/steps/000001").
double read_attribute(const std::filesystem::path& file, const std::string& object, const std::string& name);
/// A string or string-array attribute (e.g. "/mesh" block_names).
std::vector<std::string> read_string_attribute(const std::filesystem::path& file, const std::string& object,
                                               const std::string& name);
/// Member names of a group, sorted ("/steps" → 000000, 000001, …).
std::vector<std::string> list_group(const std::filesystem::path& file, const std::string& group);

}  // namespace meniscus
