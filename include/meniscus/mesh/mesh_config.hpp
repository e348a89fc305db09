// SPDX-License-Identifier: MIT
// The deck's [mesh] table: which gmsh file, its scale and its .geo parameters.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "meniscus/core/source_ref.hpp"

namespace meniscus {

struct MeshConfig {
  SourceRef where;
  std::filesystem::path file;  ///< .msh (format 4) or .geo; relative paths are relative to the deck's folder
  double scale = 1.0;          ///< coordinates are multiplied by this (e.g. 1e-3 for a mesh in mm)
  std::vector<std::pair<std::string, double>> parameters;  ///< .geo DefineNumber overrides, by name
};

}  // namespace meniscus
