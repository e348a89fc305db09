// SPDX-License-Identifier: MIT
// A 64-bit fingerprint of the mesh a run uses: cell kind, node coordinates (bits), every block, facet set and node
// set by name and connectivity. A checkpoint records it so that a restart on another mesh (another file, another
// mesh.scale or mesh.parameters) is refused, naming both.
#pragma once
#include <cstdint>
#include <string>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

std::uint64_t mesh_fingerprint(const Mesh& mesh);
/// "8f3c…" (16 hex digits) with the counts: "8f3c0a… (1250 nodes, 1176 cells)".
std::string describe_fingerprint(std::uint64_t fingerprint, std::int64_t nodes, std::int64_t cells);

}  // namespace meniscus
