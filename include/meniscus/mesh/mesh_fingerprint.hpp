// SPDX-License-Identifier: MIT
// A 64-bit fingerprint of the mesh a run uses: cell kind, node coordinates (bits), every block, facet set and node
// set by name and connectivity. A checkpoint records it so that a restart on another mesh (another file, another
// mesh.scale or mesh.parameters) is refused (checkpoint_identity.hpp).
#pragma once
#include <cstdint>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

std::uint64_t mesh_fingerprint(const Mesh& mesh);

}  // namespace meniscus
