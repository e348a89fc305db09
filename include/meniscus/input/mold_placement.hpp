// SPDX-License-Identifier: MIT
// Where each mold starts against its strand surface, checked at set-up (sanity_checks.hpp lists the others).
//
// The signed gap of every node of the contact's facet set to the mold at t = 0 (mold_surface.hpp; a section that
// changes with depth, mold_profile.hpp, at the meniscus level, where every node meets it; the strand side is the
// side of the mesh centroid, as in the run) gives:
//   - nodes more than `penetration_tolerance` behind the mold: refused, naming the contact, the node count, the
//     deepest node and its depth; a strand pushed out of a mold by the penalty springs in the first steps is not a
//     casting (a mold 1 mm inside once moved the strand 168 mm in 0.05 s);
//     unless `adjust = true` (polylines only): then the whole polyline is offset outward by the deepest penetration d, every segment
//     parallel to itself, each interior vertex P to P − d (n_a + n_b)/(1 + n_a·n_b) (n_a, n_b the unit normals of
//     its two segments, towards the strand), the end vertices along their segment's normal. Straight walls move
//     by d; corners keep their angle, and an arc of vertices becomes the concentric arc d farther out. Nothing
//     else moves (no strand node, no taper centre); the deck echo (deck.resolved.toml) holds the moved polyline.
//     Abaqus's interference adjustment moves the slave nodes instead; moving the rigid mold leaves the mesh
//     and its stress-free state untouched.
//   - a closest node farther than `far_mold_gap` from the mold: warned (a mold in mm, or on the wrong face).
#pragma once
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

inline constexpr double penetration_tolerance = 1e-5;  ///< m: a polyline chord of a rounded corner cuts ~1 µm
inline constexpr double far_mold_gap = 3e-3;           ///< m

struct MoldPlacement {
  int nodes = 0;               ///< nodes of the contact's facet set
  int penetrating = 0;         ///< of them, more than penetration_tolerance behind the mold
  double deepest = 0.0;        ///< m, the largest penetration (0 if none)
  int deepest_node = -1;       ///< mesh node of it
  double nearest_gap = std::numeric_limits<double>::infinity();  ///< m, the smallest signed gap (< 0: behind the mold)
};

/// The gaps of the facet set's nodes to the mold at t = 0.
MoldPlacement mold_placement(const ContactConfig& contact, const Mesh& mesh);

/// The polyline offset outward (away from the strand) by `distance`, as `adjust` does.
std::vector<std::array<double, 3>> offset_mold(const ContactConfig& contact, const Mesh& mesh, double distance);

/// Checks every [[contact]] of the deck: throws InputError for a strand inside a mold without `adjust`, moves
/// the mold of one with it (recording a note in deck.notes), and returns the far-mold warnings.
std::vector<std::string> check_mold_placement(Deck& deck, const Mesh& mesh);

}  // namespace meniscus
