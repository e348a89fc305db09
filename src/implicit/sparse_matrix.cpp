// SPDX-License-Identifier: MIT
#include "meniscus/implicit/sparse_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace meniscus {

SparseMatrix::SparseMatrix(int size, int per_element, std::span<const std::int32_t> element_dofs) {
  // DOF → elements (CSR), then per column the sorted union of its elements' DOFs
  const std::size_t count = element_dofs.size() / static_cast<std::size_t>(per_element);
  std::vector<std::int64_t> start(static_cast<std::size_t>(size) + 1, 0);
  for (std::int32_t d : element_dofs)
    if (d >= 0) ++start[static_cast<std::size_t>(d) + 1];
  for (int i = 0; i < size; ++i) start[i + 1] += start[i];
  std::vector<std::int32_t> elements(static_cast<std::size_t>(start.back()));
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < count; ++e)
    for (int i = 0; i < per_element; ++i) {
      const std::int32_t d = element_dofs[e * per_element + i];
      if (d >= 0) elements[static_cast<std::size_t>(fill[d]++)] = static_cast<std::int32_t>(e);
    }
  std::vector<std::int32_t> outer(static_cast<std::size_t>(size) + 1, 0), inner, column;
  for (int j = 0; j < size; ++j) {
    column.clear();
    column.push_back(j);
    for (std::int64_t k = start[j]; k < start[j + 1]; ++k) {
      const std::int32_t* dofs = &element_dofs[static_cast<std::size_t>(elements[k]) * per_element];
      for (int i = 0; i < per_element; ++i)
        if (dofs[i] >= 0) column.push_back(dofs[i]);
    }
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    inner.insert(inner.end(), column.begin(), column.end());
    outer[j + 1] = static_cast<std::int32_t>(inner.size());
  }
  matrix_.resize(size, size);
  matrix_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), matrix_.innerIndexPtr());
  set_zero();
}

void SparseMatrix::set_zero() { std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0); }

std::int64_t SparseMatrix::position(int row, int col) const {
  const int* first = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
  const int* last = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(first, last, row);
  if (it == last || *it != row) return -1;
  return it - matrix_.innerIndexPtr();
}

void SparseMatrix::add_block(const std::int32_t* dofs, int m, const double* ke) {
  const int* inner = matrix_.innerIndexPtr();
  const int* outer = matrix_.outerIndexPtr();
  double* values = matrix_.valuePtr();
  for (int j = 0; j < m; ++j) {
    const int col = dofs[j];
    if (col < 0) continue;
    const int* first = inner + outer[col];
    const int* last = inner + outer[col + 1];
    const int* prev = nullptr;  // the last row found: a node's components are consecutive rows of the column
    for (int i = 0; i < m; ++i) {
      const int row = dofs[i];
      if (row < 0) continue;
      const int* it = prev && prev + 1 < last && prev[1] == row ? prev + 1 : std::lower_bound(first, last, row);
      values[it - inner] += ke[i * m + j];  // present by construction
      prev = it;
    }
  }
}

void SparseMatrix::add(int row, int col, double v) {
  const std::int64_t k = position(row, col);
  if (k < 0) throw std::logic_error("SparseMatrix::add: entry outside the pattern");
  matrix_.valuePtr()[k] += v;
}

void SparseMatrix::eliminate(std::span<const std::uint8_t> fixed) {
  const int n = size();
  const int* inner = matrix_.innerIndexPtr();
  const int* outer = matrix_.outerIndexPtr();
  double* values = matrix_.valuePtr();
  for (int j = 0; j < n; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (fixed[j] || fixed[i]) values[k] = (i == j) ? 1.0 : 0.0;
    }
}

void SparseMatrix::diagonal(std::span<double> d) const {
  for (int j = 0; j < size(); ++j) d[static_cast<std::size_t>(j)] = matrix_.valuePtr()[position(j, j)];
}

void SparseMatrix::multiply(std::span<const double> x, std::span<double> y) const {
  std::fill(y.begin(), y.end(), 0.0);
  const int* inner = matrix_.innerIndexPtr();
  const int* outer = matrix_.outerIndexPtr();
  const double* values = matrix_.valuePtr();
  for (int j = 0; j < size(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) y[inner[k]] += values[k] * x[j];
}

double SparseMatrix::asymmetry() const {
  double largest = 0.0, worst = 0.0;
  const int* inner = matrix_.innerIndexPtr();
  const int* outer = matrix_.outerIndexPtr();
  const double* values = matrix_.valuePtr();
  for (int j = 0; j < size(); ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      largest = std::max(largest, std::abs(values[k]));
      const std::int64_t t = position(j, inner[k]);  // the pattern is structurally symmetric
      worst = std::max(worst, std::abs(values[k] - (t >= 0 ? values[t] : 0.0)));
    }
  return largest > 0.0 ? worst / largest : 0.0;
}

}  // namespace meniscus
