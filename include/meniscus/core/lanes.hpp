// SPDX-License-Identifier: MIT
// Lanes: the same arithmetic on several cells at once (one SIMD register of doubles), for the kernels whose
// cells are independent.
//
// The lanes are std::experimental::native_simd<double> (Parallelism TS 2, shipped with libstdc++ ≥ 11): 2 lanes
// with the portable x86-64 baseline (SSE2), 4 with AVX (the `native` preset). Each lane does exactly the IEEE
// operations a scalar loop would do, in the same order (+ − × ÷ and √ are correctly rounded either way), so a
// kernel written on lanes gives a cell-by-cell loop's bits; only a build that contracts a·b + c into a fused
// multiply-add (-march with FMA) rounds differently, and it does so in scalar code too.
#pragma once
#include <experimental/simd>

namespace meniscus {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;
inline constexpr int lane_count = static_cast<int>(Lanes::size());

/// Lane l holds f(l) for l < lane_count: a gather from anywhere (the cells' nodes, their rows of geometry).
template <class F>
inline Lanes gather_lanes(F&& f) {
  return Lanes([&](auto l) { return f(static_cast<int>(l)); });
}

}  // namespace meniscus
