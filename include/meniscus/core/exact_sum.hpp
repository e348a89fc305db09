// SPDX-License-Identifier: MIT
// An exact sum of doubles, whatever their order: the global sums that feed back into the solution (the
// generalized-plane-strain force and stiffness, tie forces and masses) come out with the same bits on any rank
// count and any partition.
//
// Every double is an integer multiple of 2^-1074, so a sum of doubles is exactly an integer of about 2100 bits.
// ExactSum keeps it in 32-bit digits held in signed 64-bit limbs (Kulisch's long accumulator, as in ExBLAS and
// ReproBLAS): a term adds its 53-bit mantissa, shifted to its exponent, into three limbs, with no rounding. The
// limbs of several ranks add exactly as integers (one MPI_Allreduce of int64), and value() rounds the exact
// total once, the same way everywhere. A term costs a few integer operations, so it is used for the few sums
// that need it, not for the energy diagnostics.
#pragma once
#include <array>
#include <bit>
#include <cstdint>

namespace meniscus {

class ExactSum {
 public:
  /// 2^-1074 … 2^1024 is 2098 bits, plus one shifted mantissa (85 bits) and headroom for carries.
  static constexpr int limbs = 70;

  void add(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const int biased = static_cast<int>((bits >> 52) & 0x7FF);
    if (biased == 0x7FF) {  // NaN or infinity
      ++digits[limbs];
      return;
    }
    // x = ±m · 2^(p − 1074) with p = biased − 1 for normal numbers (m has its hidden bit), 0 for subnormal ones.
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (static_cast<std::uint64_t>(biased != 0) << 52);
    const int p = biased - (biased != 0);
    const unsigned __int128 v = static_cast<unsigned __int128>(m) << (p & 31);
    const std::int64_t sign = 1 - 2 * static_cast<std::int64_t>(bits >> 63);
    std::int64_t* d = &digits[p >> 5];
    d[0] += sign * static_cast<std::int64_t>(static_cast<std::uint32_t>(v));
    d[1] += sign * static_cast<std::int64_t>(static_cast<std::uint32_t>(v >> 32));
    d[2] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(v >> 64));
    if (++pending_ >= (1 << 30)) normalize();
  }
  ExactSum& operator+=(const ExactSum& other);
  /// The total rounded to a double (NaN if a term was NaN or infinite). Deterministic: a function of the exact
  /// total only.
  double value() const;
  /// Carries so that every limb but the last is in [0, 2^32); then limbs of many ExactSums add without
  /// overflow (up to 2^30 of them). add() calls it when needed.
  void normalize();

  /// The limbs, then a count of non-finite terms: what a reduction across ranks adds as int64.
  std::array<std::int64_t, limbs + 1> digits{};

 private:
  std::int32_t pending_ = 0;  ///< adds since the last normalize
};

}  // namespace meniscus
