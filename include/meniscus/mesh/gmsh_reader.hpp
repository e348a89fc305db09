// SPDX-License-Identifier: MIT
// Reading a gmsh mesh (.msh, format 4) or meshing a .geo script on the fly, through the gmsh 4.8 C++ API.
//
// Physical groups are all the deck can refer to (see mesh.hpp): groups of the mesh dimension become cell
// blocks, groups of dimension − 1 facet sets (+ node sets of the same name), lower ones node sets. An unnamed
// group is named by its number ("7"). Only first-order quad4 (gmsh type 3) and hex8 (type 5) cells, with line2
// (type 1) and quad4 facets; anything else in a physical group is an InputError naming group and type.
//
// .geo parameters: MeshOptions::parameters override, by name, numbers the script defines with any of
//   DefineConstant[ h = {1e-4, Name "Parameters/h"} ];   (preferred; also works from the gmsh GUI/CLI)
//   h = DefineNumber[1e-4, Name "Parameters/h"];         (Name must be "Parameters/<name>" or "<name>")
//   If (!Exists(h)) h = 1e-4; EndIf
// They are set as ONELAB numbers "Parameters/<name>" and "<name>" (the Define* idioms) and defined by a
// temporary prelude script that then Includes the file (the Exists idiom).
// A parameter whose name does not occur in the script is an InputError (a typo would otherwise be ignored).
//
// gmsh is global state: read_mesh initialises and finalises it, is not thread-safe, and prints nothing unless
// it fails (the gmsh log then goes into the exception message).
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct MeshOptions {
  double scale = 1.0;  ///< coordinates are multiplied by this after reading (1e-3 for a mesh drawn in mm)
  std::vector<std::pair<std::string, double>> parameters;  ///< .geo number overrides, by name
};

/// Reads (or meshes) `file` and returns the compact mesh: 0-based nodes in increasing gmsh tag order, nodes that
/// no cell uses dropped, blocks in physical-group order, facets oriented outward, cells checked by check_cells.
/// Throws InputError naming the file and the group / gmsh element at fault.
Mesh read_mesh(const std::filesystem::path& file, const MeshOptions& options = {});

}  // namespace meniscus
