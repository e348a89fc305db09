// SPDX-License-Identifier: MIT
// A stability limit of the explicit step and the cell that sets it (reported when a step is refused).
#pragma once
#include <cmath>
#include <limits>

namespace meniscus {

/// No limit: a model with no active cell, a step with no end.
inline constexpr double unlimited = std::numeric_limits<double>::infinity();

/// A linear bulk viscosity ξ = b₁ (fraction of critical damping of the dilatational mode) shrinks the stable
/// step of a cell from 2/ω to (2/ω)(√(1+ξ²) − ξ) (Belytschko, Liu & Moran 2000, §6.2). The stable step and the
/// mass scaling both take the factor from here.
inline double bulk_viscosity_reduction(double b1) { return std::sqrt(1.0 + b1 * b1) - b1; }

struct StableStep {
  double dt = unlimited;  ///< s
  int block = -1;
  int cell = -1;  ///< local cell index in the block
};

}  // namespace meniscus
