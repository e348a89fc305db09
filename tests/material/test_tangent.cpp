// SPDX-License-Identifier: MIT
// Consistent tangents against central finite differences of each law's own update (Richardson-extrapolated, so
// the truncation error is O(δ⁴)), at elastic, plastic, creeping, liquid and phase-switch points, in 3-D and in the
// 2-D use (plane strain / generalized plane strain: strains with zero out-of-plane shears, the {xx, yy, zz, xy}
// block). Each tangent must also be symmetric (the return is radial) and, at inelastic points, far from elastic,
// so that an elastic tangent could not pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/steel.hpp"
#include "meniscus/material/steel_properties.hpp"
#include "meniscus/material/tangent.hpp"

using namespace meniscus;

static_assert(std::is_trivially_copyable_v<Steel::State>);
static_assert(std::is_trivially_copyable_v<ElasticPlastic::State>);

namespace {

MaterialConfig paper_steel() {
  MaterialConfig m;
  m.name = "paper";
  apply_steel_grade("paper_0.27C", m);
  return m;
}

MaterialConfig low_carbon_steel() {  // δ-ferrite near its solidus
  MaterialConfig m = paper_steel();
  m.steel.carbon = 0.05;
  m.thermal.liquidus = 1528.0;
  m.thermal.solidus = 1500.0;
  return m;
}

MaterialConfig weiner_boley_like() {
  MaterialConfig m;
  m.name = "ep";
  m.model = MaterialModel::elastic_plastic;
  m.elastic.youngs_modulus = Table1D({1000.0, 1500.0}, {40e9, 20e9});
  m.elastic.poisson_ratio = Table1D(0.3);
  m.elastic.thermal_strain = Table1D({0.0, 1500.0}, {-3e-2, 0.0});
  m.yield_stress = Table1D({1000.0, 1494.4}, {20e6, 0.03e6});
  return m;
}

/// A point with a history: stress-free at t0, then `steps` steps of dt along the strain direction `dir` to
/// amplitude `amp` at temperature t1 (reversing to −amp when `reverse`); returns the old state and the input of
/// one more step.
template <class M>
struct Prepared {
  typename M::State old{};
  PointInput in;
};

template <class M>
Prepared<M> prepare(const typename M::Params& p, double t0, double t1, double dt, const Voigt6& dir, double amp,
                    int steps, bool reverse = false, bool plane = false) {
  Prepared<M> out;
  M::make_stress_free(p, voigt_zero, t0, out.old);
  Voigt6 d = dir;
  if (plane) d[3] = d[4] = 0.0;
  auto strain_at = [&](double s) {
    Voigt6 e;
    for (int i = 0; i < 6; ++i) e[i] = s * d[i];
    return e;
  };
  double s = 0.0;
  const int half = steps / 2;
  for (int k = 1; k <= steps; ++k) {
    s = !reverse ? amp * k / steps : (k <= half ? amp * k / half : amp * (1.0 - 2.0 * (k - half) / half));
    typename M::State next{};
    const PointResponse r = M::update(p, out.old, {strain_at(s), t1, dt}, next);
    EXPECT_TRUE(r.converged);
    out.old = next;
  }
  const double ds = (reverse ? -1.0 : 1.0) * amp * 0.05;
  out.in = {strain_at(s + ds), t1, dt};
  return out;
}

/// dσ_i/dγ_j by Richardson-extrapolated central differences: γ_j = ε_j (normal) or 2ε_j (shear).
template <class M>
Tangent6 finite_difference(const typename M::Params& p, const typename M::State& old, const PointInput& in,
                           double delta) {
  auto stress = [&](int j, double h) {
    PointInput x = in;
    x.strain[j] += j < 3 ? h : 0.5 * h;
    typename M::State next{};
    const PointResponse r = M::update(p, old, x, next);
    EXPECT_TRUE(r.converged);
    return r.stress;
  };
  Tangent6 d{};
  for (int j = 0; j < 6; ++j) {
    const Voigt6 a = stress(j, delta), b = stress(j, -delta), c = stress(j, 0.5 * delta), e = stress(j, -0.5 * delta);
    for (int i = 0; i < 6; ++i) {
      const double coarse = (a[i] - b[i]) / (2.0 * delta), fine = (c[i] - e[i]) / delta;
      d[i * 6 + j] = (4.0 * fine - coarse) / 3.0;
    }
  }
  return d;
}

double max_abs(const Tangent6& d) {
  double m = 0.0;
  for (double x : d) m = std::max(m, std::abs(x));
  return m;
}

struct Check {
  double fd_error = 0.0;      ///< max |D_fd − D| / max |D|
  double asymmetry = 0.0;     ///< max |D_ij − D_ji| / max |D|
  double from_elastic = 0.0;  ///< max |D − D_el| / max |D|
  ActiveLaw law = ActiveLaw::elastic;
  int iterations = 0;
};

/// Compares the tangent with finite differences over all six components, or over {xx, yy, zz, xy} for the 2-D use.
template <class M>
Check check(const typename M::Params& p, const Prepared<M>& pt, double delta, bool plane = false) {
  typename M::State next{};
  const PointResponse r = M::update(p, pt.old, pt.in, next);
  EXPECT_TRUE(r.converged);
  Tangent6 d{};
  M::tangent(p, pt.old, pt.in, next, r, d);
  const Tangent6 fd = finite_difference<M>(p, pt.old, pt.in, delta);
  const Tangent6 el = elastic_tangent(r.bulk_modulus, r.shear_modulus);
  Check c;
  c.law = next.law;
  c.iterations = r.iterations;
  const double scale = max_abs(d);
  if (plane) {
    const auto b = plane_block(d), bf = plane_block(fd), be = plane_block(el);
    for (int k = 0; k < 16; ++k) {
      c.fd_error = std::max(c.fd_error, std::abs(b[k] - bf[k]) / scale);
      c.from_elastic = std::max(c.from_elastic, std::abs(b[k] - be[k]) / scale);
    }
  } else {
    for (int k = 0; k < 36; ++k) {
      c.fd_error = std::max(c.fd_error, std::abs(d[k] - fd[k]) / scale);
      c.from_elastic = std::max(c.from_elastic, std::abs(d[k] - el[k]) / scale);
    }
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) c.asymmetry = std::max(c.asymmetry, std::abs(d[i * 6 + j] - d[j * 6 + i]) / scale);
  return c;
}

void report(const std::string& what, const Check& c) {
  std::printf("%-44s law %d  its %d  |D_fd - D|/|D| %.2e  asym %.1e  |D - D_el|/|D| %.3g\n", what.c_str(),
              static_cast<int>(c.law), c.iterations, c.fd_error, c.asymmetry, c.from_elastic);
}

constexpr double tolerance = 1e-6;  // relative, of the largest entry
const Voigt6 general{1.0, -0.45, -0.25, 0.3, -0.2, 0.4};

}  // namespace

TEST(Tangent, ElasticTangentIsTheIsotropicStiffness) {
  const double K = 5e10, G = 3e10;
  const Tangent6 d = elastic_tangent(K, G);
  EXPECT_DOUBLE_EQ(d[0], K + 4.0 * G / 3.0);
  EXPECT_DOUBLE_EQ(d[1], K - 2.0 * G / 3.0);
  EXPECT_DOUBLE_EQ(d[3 * 6 + 3], G);  // σ_yz = G γ_yz
  EXPECT_EQ(d[3], 0.0);
}

TEST(Tangent, ElasticPlasticMatchesFiniteDifferences) {
  const auto p = ElasticPlastic::make_params(weiner_boley_like());
  struct Case {
    std::string name;
    double t, amp;
    bool plane, reverse;
  };
  for (const Case& k : {Case{"J2 elastic 1200 C", 1200.0, 1e-4, false, false},
                        Case{"J2 plastic 1200 C", 1200.0, 3e-3, false, false},
                        Case{"J2 plastic after reversal 1300 C", 1300.0, 3e-3, false, true},
                        Case{"J2 plastic 2-D (plane strain) 1100 C", 1100.0, 3e-3, true, false},
                        Case{"J2 plastic near solidus 1490 C", 1490.0, 1e-3, false, false}}) {
    auto pt = prepare<ElasticPlastic>(p, k.t, k.t, 1.0, general, k.amp, 4, k.reverse, k.plane);
    if (k.plane) pt.in.strain[2] = 2e-4;  // the generalized-plane-strain ε_zz
    const Check c = check<ElasticPlastic>(p, pt, 1e-9 * k.amp / 1e-3, k.plane);
    report(k.name, c);
    EXPECT_LT(c.fd_error, tolerance) << k.name;
    EXPECT_LT(c.asymmetry, 1e-14) << k.name;
    if (k.amp > 1e-4) {
      EXPECT_EQ(c.law, ActiveLaw::plastic) << k.name;
      EXPECT_GT(c.from_elastic, 0.1) << k.name;  // perfect plasticity: the n⊗n stiffness is gone
    } else {
      EXPECT_EQ(c.law, ActiveLaw::elastic) << k.name;
      EXPECT_LT(c.from_elastic, 1e-15) << k.name;
    }
  }
}

TEST(Tangent, SteelLawsMatchFiniteDifferences) {
  const auto paper = Steel::make_params(paper_steel());
  const auto low_c = Steel::make_params(low_carbon_steel());
  struct Case {
    std::string name;
    const Steel::Params* p;
    double t0, t1, dt, amp;
    bool plane, reverse;
    ActiveLaw law;
  };
  const Case cases[] = {
      {"Kozlowski 1300 C, dt 1e-4 s (explicit step)", &paper, 1300, 1300, 1e-4, 2e-3, false, false, ActiveLaw::kozlowski},
      {"Kozlowski 1300 C, dt 0.1 s", &paper, 1300, 1300, 0.1, 2e-3, false, false, ActiveLaw::kozlowski},
      {"Kozlowski 1100 C, dt 1 s", &paper, 1100, 1100, 1.0, 3e-3, false, false, ActiveLaw::kozlowski},
      {"Kozlowski 1400 C, dt 10 s", &paper, 1400, 1400, 10.0, 5e-3, false, false, ActiveLaw::kozlowski},
      {"Kozlowski 1250 C, reversal, dt 0.5 s", &paper, 1250, 1250, 0.5, 3e-3, false, true, ActiveLaw::kozlowski},
      {"Kozlowski 2-D GPS 1350 C, dt 0.2 s", &paper, 1350, 1350, 0.2, 2e-3, true, false, ActiveLaw::kozlowski},
      {"delta ferrite 1490 C, dt 1e-3 s", &low_c, 1490, 1490, 1e-3, 2e-3, false, false, ActiveLaw::delta_ferrite},
      {"delta ferrite 1480 C, dt 0.5 s", &low_c, 1480, 1480, 0.5, 3e-3, false, false, ActiveLaw::delta_ferrite},
      {"delta ferrite 2-D GPS 1495 C, dt 0.1 s", &low_c, 1495, 1495, 0.1, 2e-3, true, false, ActiveLaw::delta_ferrite},
      {"liquid J2 1450 C (flowing)", &paper, 1450, 1450, 0.1, 1e-3, false, false, ActiveLaw::liquid},
      {"liquid J2 1450 C (below 0.01 MPa)", &paper, 1450, 1450, 0.1, 1e-9, false, false, ActiveLaw::liquid},
      {"switch Kozlowski 1405 -> liquid 1420 C", &paper, 1405, 1405, 0.1, 2e-3, false, false, ActiveLaw::liquid},
      {"switch liquid 1430 -> Kozlowski 1405 C", &paper, 1430, 1430, 0.1, 2e-3, false, false, ActiveLaw::kozlowski},
      {"switch Kozlowski 1470 -> delta 1490 C", &low_c, 1470, 1470, 0.1, 2e-3, false, false, ActiveLaw::delta_ferrite},
      {"switch Kozlowski 700 -> elastic 590 C", &paper, 700, 700, 0.1, 1e-3, false, false, ActiveLaw::elastic},
  };
  // the phase switches: prepared at t1 = t0, then the last step at the other temperature
  const double switch_to[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1420, 1405, 1490, 590};
  int i = 0;
  for (const Case& k : cases) {
    auto pt = prepare<Steel>(*k.p, k.t0, k.t1, k.dt, general, k.amp, 6, k.reverse, k.plane);
    if (switch_to[i] > 0) pt.in.temperature = switch_to[i];
    if (k.plane) pt.in.strain[2] = -0.3 * k.amp;  // the generalized-plane-strain ε_zz
    ++i;
    // δ: small against the scale on which the flow stress bends, ~ (overstress / f3) / 3μ ≈ 1e-6
    const Check c = check<Steel>(*k.p, pt, std::max(1e-11, 1e-9 * k.amp / 1e-3), k.plane);
    report(k.name, c);
    EXPECT_EQ(c.law, k.law) << k.name;
    EXPECT_LT(c.fd_error, tolerance) << k.name;
    EXPECT_LT(c.asymmetry, 1e-14) << k.name;
    if (k.law == ActiveLaw::elastic || k.amp < 1e-6) {
      EXPECT_LT(c.from_elastic, 1e-15) << k.name;
    } else {
      EXPECT_GT(c.from_elastic, 100 * tolerance) << k.name;  // an elastic tangent would miss by ≥ 100× the tolerance
    }
  }
}
