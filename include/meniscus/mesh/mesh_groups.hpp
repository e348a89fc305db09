// SPDX-License-Identifier: MIT
// Looking up the groups a deck names, with an error that lists what the mesh does have.
#pragma once
#include <string>

#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

/// The block / facet set / node set called `name`; otherwise InputError "<where>: mesh has no cell block 'x'
/// (blocks: a, b)". `where` is the deck location (SourceRef::str()) or any context for the message.
const CellBlock& require_block(const Mesh& mesh, const std::string& name, const std::string& where);
const FacetSet& require_facet_set(const Mesh& mesh, const std::string& name, const std::string& where);
const NodeSet& require_node_set(const Mesh& mesh, const std::string& name, const std::string& where);

}  // namespace meniscus
