// SPDX-License-Identifier: MIT
// Bounded Newton–Raphson for one monotone scalar equation f(x) = 0 whose root is known to lie in [lo, hi].
//
// Koric & Thomas 2006 (IJNME 66:1955) integrate the creep laws by "implicit integration followed by a bounded
// Newton–Raphson iteration" (after Lush, Weber & Anand 1989, Int. J. Plasticity 5:521); ours is the safeguarded
// Newton of Numerical Recipes' `rtsafe` (Press et al. 2007, §9.4), docs/materials.md "Local integration":
//   - every evaluation shrinks the bracket: the end whose residual has the sign of f(x) moves to x;
//   - a Newton step x − f/f′ is taken only when it is finite, falls strictly inside the bracket and the residual
//     has at least halved the last step's progress; otherwise the bracket is bisected.
// So infinite or zero derivatives (Kozlowski's hardening slope at ε = 0 when f2 < 1, the power-law rate term at
// a zero increment) cost a bisection, never a NaN, and the bracket at least halves every two iterations.
// The iteration cap is explicit and a failure is reported, not hidden.
#pragma once
#include <algorithm>
#include <cmath>

namespace meniscus {

/// A residual and its derivative at one point.
struct ValueSlope {
  double value = 0.0;
  double slope = 0.0;
};

struct BoundedNewtonOptions {
  int max_iterations = 60;        ///< hard cap (60 bisections shrink any double bracket to round-off)
  double value_tolerance = 0.0;   ///< converged when |f| ≤ this (units of f)
  double width_tolerance = 1e-15; ///< converged when hi − lo ≤ this × max(|lo|, |hi|)
};

struct ScalarRoot {
  double x = 0.0;        ///< the root, or the best estimate inside the bracket when not converged
  int iterations = 0;    ///< residual evaluations
  bool converged = false;
};

/// Solves f(x) = 0 on [lo, hi]. `f(x)` returns ValueSlope. `f_lo_positive` gives the sign of f at lo (f at hi has
/// the other sign); the caller knows it from the physics, so no evaluation is spent on the ends. `guess` outside
/// the open bracket (or not finite) starts from the midpoint.
template <class F>
ScalarRoot bounded_newton(F&& f, double lo, double hi, double guess, bool f_lo_positive,
                          const BoundedNewtonOptions& options) {
  double x = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
  double step_before_last = hi - lo;
  double last_step = step_before_last;
  for (int it = 1; it <= options.max_iterations; ++it) {
    const ValueSlope r = f(x);
    if (std::abs(r.value) <= options.value_tolerance) return {x, it, true};
    // (i) shrink the bracket with the sign of the residual
    if ((r.value > 0.0) == f_lo_positive) {
      lo = x;
    } else {
      hi = x;
    }
    if (hi - lo <= options.width_tolerance * std::max(std::abs(lo), std::abs(hi))) return {0.5 * (lo + hi), it, true};
    // (ii) Newton step if it is finite, inside the bracket and converging fast enough; else (iii) bisect
    const double newton = x - r.value / r.slope;
    const bool inside = newton > lo && newton < hi;  // false for NaN and ±inf
    const bool fast = std::abs(2.0 * r.value) <= std::abs(step_before_last * r.slope);
    step_before_last = last_step;
    if (inside && fast) {
      last_step = newton - x;
      if (last_step == 0.0) return {x, it, true};
      x = newton;
    } else {
      last_step = 0.5 * (hi - lo);
      x = lo + last_step;
    }
  }
  return {x, options.max_iterations, false};
}

}  // namespace meniscus
