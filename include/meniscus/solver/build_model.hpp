// SPDX-License-Identifier: MIT
// Deck + Mesh → Model: resolve groups to node/DOF lists, precompute geometry, allocate every array once.
#pragma once

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

/// Builds the model. The deck must already be validated against the mesh. Its nodal sums (capacities, masses,
/// boundary areas) are this mesh's; a partitioned run redoes them across ranks with lump_cell_masses and
/// lump_boundary_terms.
Model build_model(const Deck& deck, const Mesh& mesh);

/// Marks the ties that contain a node under a kinematic condition of their component as following it, decided
/// on the whole (global) `mesh` so that every rank agrees.
void resolve_tie_constraints(const Deck& deck, const Mesh& mesh, Model& model);

}  // namespace meniscus
