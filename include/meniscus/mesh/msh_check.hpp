// SPDX-License-Identifier: MIT
// A strict reading of a .msh file before gmsh sees it.
//
// gmsh 4.8's reader trusts the counts and tags it reads: a negative element count in a block header corrupts its
// heap and aborts the process (found by fuzzing the mesh reader), a count larger than the file makes it allocate
// for data that is not there, a tag that no node has leaves a null pointer behind. So every .msh is read here
// first, with every count, tag and reference checked, and only a file that passes goes to gmsh. What passes:
//
//   - MSH 4.1 or 2.2, ASCII (gmsh's default; binary files are refused with a message saying how to write ASCII),
//     one record per line as gmsh writes them;
//   - the sections $MeshFormat (first), $PhysicalNames, $Entities (4.1; before $Nodes), $Nodes, $Elements, each at
//     most once; other gmsh sections ($Periodic, $NodeData, $PartitionedEntities, ...) are refused; sections gmsh
//     does not know are skipped, as gmsh skips them;
//   - counts that agree with the records that follow, tags in [1, 2^31), unique per kind, element types 1–19 with
//     their node counts, every entity, node and bounding-entity reference defined, finite coordinates.
//
// Anything else is an InputError "FILE:LINE: $Section: what is wrong", exit 2.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace meniscus {

/// Throws InputError naming the file, the line and the section of the first problem. `name` names the text in
/// messages.
void check_msh_text(std::string_view text, const std::string& name);
/// Reads `file` and checks it. Throws InputError.
void check_msh_file(const std::filesystem::path& file);

}  // namespace meniscus
