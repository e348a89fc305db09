// SPDX-License-Identifier: MIT
// A square sparse matrix whose pattern is the union of dense element blocks, built once from the mesh, with
// values refilled every Newton iteration without allocation.
//
// Storage is compressed sparse column (Eigen's default, what its solvers and the SuiteSparse wrappers take), with
// the row indices of every column sorted. An element block K_e over the DOFs d_0 … d_{m−1} is added entry by entry:
// entry (d_i, d_j) is found by binary search in column d_j (a column holds ≈ 20 rows in 2D, ≈ 80 in 3D), or, when
// d_i follows the row just found (a node's components), as the next entry, so no map of the cells' slots is
// stored (it would take 2.3 kB per hex8). Prescribed DOFs are eliminated symmetrically (their rows and columns zeroed,
// a one on the diagonal), which keeps a symmetric matrix symmetric; the caller zeroes their residual.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/SparseCore>

namespace meniscus {

class SparseMatrix {
 public:
  SparseMatrix() = default;
  /// The pattern of `count` elements of `per_element` DOFs each, listed in element_dofs[e*per_element + i]
  /// (a negative entry: that slot is absent, e.g. a node that carries no DOF). Every diagonal entry is present.
  SparseMatrix(int size, int per_element, std::span<const std::int32_t> element_dofs);

  int size() const { return static_cast<int>(matrix_.rows()); }
  std::int64_t nonzeros() const { return matrix_.nonZeros(); }

  void set_zero();
  /// Adds the row-major block ke (m × m) over dofs[0..m) (negative: skipped).
  void add_block(const std::int32_t* dofs, int m, const double* ke);
  /// Adds v at (row, col), which must be in the pattern (std::logic_error otherwise).
  void add(int row, int col, double v);
  /// Zeroes the rows and columns of the DOFs with fixed[d] ≠ 0 and puts 1 on their diagonals (one pass).
  void eliminate(std::span<const std::uint8_t> fixed);
  /// The diagonal entries (size() of them).
  void diagonal(std::span<double> d) const;
  /// y = A x.
  void multiply(std::span<const double> x, std::span<double> y) const;
  /// max |A_ij − A_ji| / max |A_ij| (0 for a symmetric matrix).
  double asymmetry() const;

  const Eigen::SparseMatrix<double>& eigen() const { return matrix_; }
  Eigen::SparseMatrix<double>& eigen() { return matrix_; }

 private:
  std::int64_t position(int row, int col) const;  ///< index into the values, −1 outside the pattern
  Eigen::SparseMatrix<double> matrix_;  ///< compressed, column-major, sorted rows
};

}  // namespace meniscus
