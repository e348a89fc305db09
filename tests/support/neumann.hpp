// SPDX-License-Identifier: MIT
// The one-phase Stefan problem (Neumann's solution, e.g. Carslaw & Jaeger 1959 §11.2): a liquid at its melting
// point whose surface is held below it freezes with a front at s(t) = 2 λ √(α t), where λ solves
// λ e^{λ²} erf(λ) = St/√π and St = c (T_m − T_s)/L. Shared by the explicit and implicit heat tests.
#pragma once
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>

namespace meniscus::test {

/// λ of Neumann's solution for Stefan number `stefan`, by Brent's method to 1e-14.
inline double neumann_lambda(double stefan) {
  struct P { double st; } p{stefan};
  gsl_function F;
  F.function = [](double l, void* v) {
    return l * std::exp(l * l) * std::erf(l) - static_cast<P*>(v)->st / std::sqrt(M_PI);
  };
  F.params = &p;
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, 1e-6, 5.0);
  double r = 0.0;
  for (int i = 0; i < 200; ++i) {
    gsl_root_fsolver_iterate(s);
    r = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-14) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return r;
}

}  // namespace meniscus::test
