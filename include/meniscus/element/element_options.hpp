// SPDX-License-Identifier: MIT
// The per-block element choices: integration rule and, in 2D, the out-of-plane kinematics.
#pragma once

namespace meniscus {

/// full: 2^D Gauss points; reduced: one point with Flanagan–Belytschko hourglass control.
enum class Integration { full, reduced };
/// 2D only: ε_zz = 0, or ε_zz one global degree of freedom (generalized plane strain).
enum class PlaneMode { plane_strain, generalized_plane_strain };

}  // namespace meniscus
