// SPDX-License-Identifier: MIT
#include "meniscus/core/exact_sum.hpp"

#include <cmath>
#include <limits>

namespace meniscus {

ExactSum& ExactSum::operator+=(const ExactSum& other) {
  for (int k = 0; k <= limbs; ++k) digits[k] += other.digits[k];
  pending_ += other.pending_ + 1;
  if (pending_ >= (1 << 30)) normalize();
  return *this;
}

void ExactSum::normalize() {
  for (int k = 0; k + 1 < limbs; ++k) {
    const std::int64_t carry = digits[k] >> 32;  // floor division by 2^32
    digits[k] -= carry * (std::int64_t{1} << 32);
    digits[k + 1] += carry;
  }
  pending_ = 0;
}

double ExactSum::value() const {
  if (digits[limbs] != 0) return std::numeric_limits<double>::quiet_NaN();
  ExactSum s = *this;
  s.normalize();
  // The sign sits in the top limb; take the magnitude.
  const bool negative = s.digits[limbs - 1] < 0;
  if (negative) {
    for (int k = 0; k < limbs; ++k) s.digits[k] = -s.digits[k];
    s.normalize();
  }
  int top = limbs - 1;
  while (top >= 0 && s.digits[top] == 0) --top;
  if (top < 0) return 0.0;
  // The three leading digits (at least 65 significant bits) added from the top; the lower ones would move the
  // result by under 2^-64 relative. Within an ulp of the exact total, and deterministic, since the digits are.
  double hi = 0.0;
  for (int k = top; k >= 0 && k > top - 3; --k) hi += std::ldexp(static_cast<double>(s.digits[k]), 32 * k - 1074);
  return negative ? -hi : hi;
}

}  // namespace meniscus
