// SPDX-License-Identifier: MIT
// Several piecewise-linear tables y_k(x) on ONE uniform grid, looked up with one segment search.
//
//   s = (x − x0)/Δx,  i = ⌊s⌋,  y_k(x) = y_k,i + (s − i)(y_k,i+1 − y_k,i),  end values held outside [x0, x_n−1]
//
// The same interpolation as Table1D (core/table.hpp), to round-off, but inline and with the values of one
// grid node stored side by side: the steel point reads E, the thermal strain and the ferrite share at one
// temperature from one cache line instead of three calls, three searches and three divisions. Built only
// from tables that share a uniform grid (the generated steel tables do); otherwise `empty()` and the caller
// uses the Table1D objects.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "meniscus/core/table.hpp"

namespace meniscus {

template <int K>
class UniformColumns {
 public:
  UniformColumns() = default;

  /// Fuses `tables` when all are uniform (Table1D's 1e-9 spacing test) on exactly the same grid of ≥ 2 nodes.
  static UniformColumns fuse(const std::array<const Table1D*, K>& tables) {
    UniformColumns u;
    const std::vector<double>& x = tables[0]->x();
    if (x.size() < 2) return u;
    for (const Table1D* t : tables)
      if (t->x() != x) return u;
    const double dx = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
    for (std::size_t i = 1; i < x.size(); ++i)
      if (!(std::abs((x[i] - x[i - 1]) - dx) <= 1e-9 * dx)) return u;
    u.x0_ = x.front();
    u.x1_ = x.back();
    u.inv_dx_ = 1.0 / dx;
    u.segments_ = static_cast<int>(x.size()) - 1;
    u.y_.resize(x.size() * K);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < K; ++k) u.y_[i * K + k] = tables[k]->y()[i];
    return u;
  }

  bool empty() const { return y_.empty(); }

  /// All K values at x.
  std::array<double, K> operator()(double x) const {
    std::array<double, K> out;
    const double* y = y_.data();
    if (!(x > x0_)) {  // also NaN: the caller has already refused non-finite input
      for (int k = 0; k < K; ++k) out[k] = y[k];
      return out;
    }
    if (x >= x1_) {
      for (int k = 0; k < K; ++k) out[k] = y[segments_ * K + k];
      return out;
    }
    const double s = (x - x0_) * inv_dx_;
    int i = static_cast<int>(s);
    if (i >= segments_) i = segments_ - 1;  // x just below x1 with s rounded up
    const double f = s - i;
    const double* a = y + i * K;
    for (int k = 0; k < K; ++k) out[k] = a[k] + f * (a[K + k] - a[k]);
    return out;
  }

 private:
  double x0_ = 0.0, x1_ = 0.0, inv_dx_ = 0.0;
  int segments_ = 0;
  std::vector<double> y_;  ///< [node * K + column]
};

}  // namespace meniscus
