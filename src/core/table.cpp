// SPDX-License-Identifier: MIT
#include "meniscus/core/table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace meniscus {

Table1D::Table1D(double constant) : x_{0.0}, y_{constant} {}

Table1D::Table1D(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  if (x_.empty() || x_.size() != y_.size()) throw std::invalid_argument("table needs equal, non-zero numbers of x and y");
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("table x values must be strictly increasing");
  slope_.resize(x_.size() - 1);
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) slope_[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  if (x_.size() >= 3) {
    const double dx = (x_.back() - x_.front()) / static_cast<double>(x_.size() - 1);
    bool uniform = true;
    for (std::size_t i = 1; i < x_.size() && uniform; ++i)
      uniform = std::abs((x_[i] - x_[i - 1]) - dx) <= 1e-9 * dx;
    if (uniform) inv_dx_ = 1.0 / dx;
  }
}

bool Table1D::is_increasing() const {
  for (std::size_t i = 1; i < y_.size(); ++i)
    if (!(y_[i] > y_[i - 1])) return false;
  return true;
}

double Table1D::min_value() const { return *std::min_element(y_.begin(), y_.end()); }
double Table1D::max_value() const { return *std::max_element(y_.begin(), y_.end()); }

Table1D Table1D::inverse() const {
  if (!is_increasing()) throw std::logic_error("only a strictly increasing table can be inverted");
  return Table1D(y_, x_);
}

}  // namespace meniscus
