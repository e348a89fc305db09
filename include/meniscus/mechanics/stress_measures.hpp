// SPDX-License-Identifier: MIT
// Scalar measures of a stress for output: the von Mises equivalent stress and the principal stresses.
//
//   σ_vm = √( ½[(σxx − σyy)² + (σyy − σzz)² + (σzz − σxx)²] + 3 (σyz² + σxz² + σxy²) )
//   σ1 ≥ σ2 ≥ σ3: the eigenvalues of the symmetric tensor, in closed form (Smith 1961, "Eigenvalues of a
//   symmetric 3 × 3 matrix", Comm. ACM 4:168): with q = tr σ / 3, p = √(‖σ − qI‖²/6), B = (σ − qI)/p,
//   φ = acos(det B / 2)/3:  σ1 = q + 2p cos φ,  σ3 = q + 2p cos(φ + 2π/3),  σ2 = 3q − σ1 − σ3.
// In 2D the out-of-plane σzz is one of the three (plane strain and generalized plane strain carry it).
// Voigt order xx yy zz yz xz xy (core/voigt.hpp), Pa.
#pragma once
#include <array>
#include <span>
#include <vector>

namespace meniscus {

double von_mises_stress(const double* voigt);
std::array<double, 3> principal_stresses(const double* voigt);  ///< σ1 ≥ σ2 ≥ σ3

/// Per cell of an E × 6 Voigt field: von Mises (E) and the principal stresses (three E-long fields).
void stress_measures(std::span<const double> voigt, std::vector<double>& von_mises,
                     std::array<std::vector<double>, 3>& principal);

}  // namespace meniscus
