// SPDX-License-Identifier: MIT
// Piecewise-linear tables y(x), the representation of every temperature-dependent property.
//
// Outside [x_front, x_back] the end values are held constant. A table with one point is a constant. Tables are
// data, never constants in code: the steel models generate them from the property specification and a deck can
// replace any of them. Evaluation is O(1) for uniformly spaced tables (the generated ones) and a short binary
// search otherwise. Each segment's slope s_i = (y_{i+1} − y_i)/(x_{i+1} − x_i) is stored, so a lookup is
// y_i + (x − x_i) s_i with no division (it runs several times per material point and node each step).
#pragma once
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace meniscus {

class Table1D {
 public:
  Table1D() = default;
  explicit Table1D(double constant);
  /// Throws std::invalid_argument unless x is strictly increasing, sizes match and are non-zero.
  Table1D(std::vector<double> x, std::vector<double> y);

  /// Samples f on a uniform grid of n ≥ 2 points over [x0, x1].
  template <class F>
  static Table1D sample(F&& f, double x0, double x1, std::size_t n) {
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = x0 + (x1 - x0) * static_cast<double>(i) / static_cast<double>(n - 1);
      y[i] = f(x[i]);
    }
    return Table1D(std::move(x), std::move(y));
  }

  // Evaluated in every material point and node each step, so defined inline below.
  double operator()(double x) const;
  /// Slope dy/dx of the segment containing x (0 outside the table and for constants).
  double slope(double x) const;

  bool empty() const { return x_.empty(); }  ///< default-constructed: "not given"
  bool is_constant() const { return x_.size() <= 1; }
  bool is_increasing() const;  ///< y strictly increasing (required of enthalpy, invertible tables)
  double min_value() const;
  double max_value() const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

  /// Inverse x(y) of a strictly increasing table. Throws std::logic_error otherwise.
  Table1D inverse() const;

 private:
  std::size_t segment(double x) const;  ///< i such that x_[i] <= x < x_[i+1], clamped to [0, n-2]

  std::vector<double> x_, y_;
  std::vector<double> slope_;  ///< per segment (n − 1 entries), y units per x unit
  double inv_dx_ = 0.0;  ///< 1/spacing when uniform, else 0
};

inline std::size_t Table1D::segment(double x) const {
  const std::size_t n = x_.size();
  if (inv_dx_ > 0.0) {
    const double s = (x - x_.front()) * inv_dx_;
    if (s <= 0.0) return 0;
    const auto i = static_cast<std::size_t>(s);
    return i < n - 2 ? i : n - 2;
  }
  // Non-uniform: the first interior break point above x, i.e. upper_bound over x_[1 .. n-2]; short tables (the
  // usual non-uniform ones: 2-point tables return at once) scan linearly, which finds the same point.
  if (n > 16) return static_cast<std::size_t>(std::upper_bound(x_.begin() + 1, x_.end() - 1, x) - x_.begin()) - 1;
  std::size_t i = 1;
  while (i < n - 1 && !(x < x_[i])) ++i;
  return i - 1;
}

inline double Table1D::operator()(double x) const {
  const std::size_t n = x_.size();
  if (n == 1 || x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const std::size_t i = segment(x);
  return y_[i] + (x - x_[i]) * slope_[i];
}

inline double Table1D::slope(double x) const {
  const std::size_t n = x_.size();
  if (n == 1 || x < x_.front() || x > x_.back()) return 0.0;
  return slope_[segment(x)];
}

}  // namespace meniscus
