// SPDX-License-Identifier: MIT
// What a checkpoint must agree with to be restarted: the mesh and the model part of the deck.
//
// A checkpoint stores, before the state, its run's identity: the run id, a 64-bit FNV-1a hash of the mesh
// (coordinates, blocks and their connectivity) with the node and cell counts, and the model part of the resolved
// deck (describe_deck: [mesh] but its file path, materials, blocks, initial and boundary conditions, contacts).
// A restart may change the time control, the output and the parallel keys (a later end, more outputs, another
// step schedule); any other difference is refused, and the message names it: the mesh counts and hashes, or
// the deck keys that differ, with both values of the first.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct CheckpointIdentity {
  std::string run_id;
  std::uint64_t mesh_hash = 0;
  std::int64_t nodes = 0, cells = 0;
  std::string model;  ///< the model part of the resolved deck, one "key = value" line per key

  std::string serialize() const;
  static CheckpointIdentity parse(const std::string& text);
};

std::uint64_t mesh_hash(const Mesh& mesh);

/// The identity of a run of `deck` on `mesh`.
CheckpointIdentity checkpoint_identity(const Deck& deck, const Mesh& mesh, const std::string& run_id);

/// "" when `saved` (the checkpoint's) and `now` agree; else what differs, for the message of the refusal.
std::string describe_mismatch(const CheckpointIdentity& saved, const CheckpointIdentity& now);

}  // namespace meniscus
