// SPDX-License-Identifier: MIT
// The output folder checked before anything is written, so that a folder that cannot be used is a bad input
// (exit 2, nothing written) rather than an HDF5 failure half-way into a run.
#pragma once
#include <filesystem>
#include <string_view>

namespace meniscus {

/// Throws InputError naming `option` (e.g. "-o results/x") when `dir` exists and is not a directory, or when
/// neither it (if it exists) nor its nearest existing ancestor (if it does not) is a directory this process can
/// create files in (permissions, a read-only file system). Creates and writes nothing.
void check_output_directory(const std::filesystem::path& dir, std::string_view option);

}  // namespace meniscus
