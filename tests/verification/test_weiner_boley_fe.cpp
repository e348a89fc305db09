// SPDX-License-Identifier: MIT
// FE verification of the Weiner–Boley solidifying plate (Koric, Hibbeler & Thomas 2009, §3, Figs. 6–7): the
// decks cases/weiner_boley_2d.toml (generalized plane strain quad4) and cases/weiner_boley_3d.toml (one-layer hex8
// slice, y and z each fixed on one face and tied on the other) run to 21 s and are compared at 5 s and 21 s with
// the semi-analytical solution of include/meniscus/verification/weiner_boley.hpp:
//   temperature  |T_FE − T_ref| ≤ 1 °C at every node farther than one cell h from the front s(t)
//   σy and σz    surface (first cell) within 3 %, peak tension within 3 %, positions of the peak and of the zero
//                crossing within 0.2 mm, RMS over the solid within 5 % of the peak
//   2D vs 3D     every cell within 1 % of the peak tension
// Like is compared with like: the one-point cells give their stress at the centroid, so the reference is taken
// at the same centroids. The peak is located by a parabola through the largest cell and its neighbours, the zero
// crossing by linear interpolation between centroids; the reference profile goes through the same estimators.
// The implicit decks (cases/weiner_boley_{2d,3d}_implicit.toml) meet the same criteria.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"
#include "meniscus/verification/weiner_boley.hpp"

using namespace meniscus;

namespace {

/// FE state at one output time, cells sorted by centroid x.
struct Profile {
  double t = 0.0;                 ///< s
  double h = 0.0;                 ///< cell size, m
  std::vector<double> xc;         ///< cell centroid x, m
  std::vector<double> sy, sz;     ///< σy, σz at the cells, Pa
  std::vector<double> xn, Tn;     ///< node x (m) and temperature (°C)
};

struct CaseResult {
  std::vector<Profile> profiles;  ///< at 5 s and 21 s
  double wall_s = 0.0;
  long steps = 0;
  double max_ke_se = 0.0;
  double max_added_mass = 0.0;
};

constexpr double kOutputTimes[] = {5.0, 21.0};

Profile capture(const Simulation& sim, const Mesh& mesh) {
  const int npc = nodes_per_cell(mesh.kind);
  std::vector<double> xc;
  for (const CellBlock& b : mesh.blocks) {
    for (int c = 0; c < b.num_cells(mesh.kind); ++c) {
      double x = 0.0;
      for (int a = 0; a < npc; ++a) x += mesh.coordinates[3 * b.cells_to_nodes[npc * c + a]];
      xc.push_back(x / npc);
    }
  }
  const std::vector<double> stress = cell_stress(sim.model());
  std::vector<int> order(xc.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return xc[a] < xc[b]; });
  Profile p;
  p.t = sim.time();
  for (int e : order) {
    p.xc.push_back(xc[e]);
    p.sy.push_back(stress[6 * e + 1]);
    p.sz.push_back(stress[6 * e + 2]);
  }
  p.h = p.xc[1] - p.xc[0];
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    p.xn.push_back(mesh.coordinates[3 * n]);
    p.Tn.push_back(sim.model().T[n]);
  }
  return p;
}

CaseResult run_case(const std::string& deck, const std::vector<std::string>& overrides = {}) {
  const Case c = load_case(std::string(MENISCUS_SOURCE_DIR) + "/cases/" + deck, overrides);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  CaseResult r;
  for (double t : kOutputTimes) {
    while (sim.time() < t * (1 - 1e-14)) sim.step(t);
    r.profiles.push_back(capture(sim, c.mesh));
  }
  r.steps = sim.steps();
  r.max_ke_se = sim.energy().ke_se.value;
  r.max_added_mass = sim.energy().added_mass.value;
  return r;
}

/// Peak value and position: parabola through the largest sample and its neighbours.
std::pair<double, double> peak_of(const std::vector<double>& x, const std::vector<double>& s) {
  const auto i = static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin());
  if (i == 0 || i + 1 == s.size()) return {s[i], x[i]};
  const double y0 = s[i - 1], y1 = s[i], y2 = s[i + 1], den = y0 - 2 * y1 + y2;
  const double d = den != 0.0 ? 0.5 * (y0 - y2) / den : 0.0;
  return {y1 - 0.25 * (y0 - y2) * d, x[i] + d * (x[i + 1] - x[i])};
}

/// First change from compression to tension, linear between samples; NaN if none.
double zero_crossing_of(const std::vector<double>& x, const std::vector<double>& s) {
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (s[i] < 0.0 && s[i + 1] >= 0.0) return x[i] + (x[i + 1] - x[i]) * (-s[i]) / (s[i + 1] - s[i]);
  return std::nan("");
}

class WeinerBoleyFe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    two_d_ = new CaseResult(run_case("weiner_boley_2d.toml"));
    three_d_ = new CaseResult(run_case("weiner_boley_3d.toml"));
    auto_ = new CaseResult(run_case("weiner_boley_2d.toml", {"time.target_dt=auto"}));
  }
  static void TearDownTestSuite() {
    delete two_d_;
    delete three_d_;
    delete auto_;
  }
  static CaseResult* two_d_;
  static CaseResult* three_d_;
  static CaseResult* auto_;  ///< the 2D case with target_dt = "auto"
  const WeinerBoley ref_{};
};
CaseResult* WeinerBoleyFe::two_d_ = nullptr;
CaseResult* WeinerBoleyFe::three_d_ = nullptr;
CaseResult* WeinerBoleyFe::auto_ = nullptr;

void expect_temperature(const WeinerBoley& ref, const Profile& p, const char* name) {
  const double s = ref.front_position(p.t);
  double worst = 0.0, where = 0.0;
  for (std::size_t n = 0; n < p.xn.size(); ++n) {
    if (std::abs(p.xn[n] - s) <= p.h * (1 + 1e-9)) continue;
    const double e = std::abs(p.Tn[n] - ref.temperature(p.xn[n], p.t));
    if (e > worst) worst = e, where = p.xn[n];
  }
  std::printf("%s t = %g s: max |T - T_ref| away from the front %.3f C at x = %.2f mm (front %.3f mm)\n", name,
              p.t, worst, where * 1e3, s * 1e3);
  EXPECT_LE(worst, 1.0) << name << " at t = " << p.t << " s, x = " << where * 1e3 << " mm";
}

void expect_stress(const WeinerBoley& ref, const Profile& p, const std::vector<double>& fe, const char* name) {
  std::vector<double> r(p.xc.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = ref.stress(p.xc[i], p.t);
  const double s_front = ref.front_position(p.t);
  const auto [pk, xp] = peak_of(p.xc, fe);
  const auto [pk_ref, xp_ref] = peak_of(p.xc, r);
  const double x0 = zero_crossing_of(p.xc, fe), x0_ref = zero_crossing_of(p.xc, r);
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (p.xc[i] < s_front) sum2 += (fe[i] - r[i]) * (fe[i] - r[i]), ++n;
  const double rms = std::sqrt(sum2 / n) / ref.peak_tension();
  const double surface = std::abs(fe[0] - r[0]) / std::abs(r[0]);
  const double peak = std::abs(pk - pk_ref) / pk_ref;
  std::printf("%s t = %g s: surface %.3f (ref %.3f) MPa %.2f %%, peak %.3f (ref %.3f) MPa %.2f %% at %.3f (ref %.3f) "
              "mm, zero %.3f (ref %.3f) mm, RMS %.2f %% of the peak\n",
              name, p.t, fe[0] * 1e-6, r[0] * 1e-6, 100 * surface, pk * 1e-6, pk_ref * 1e-6, 100 * peak, xp * 1e3,
              xp_ref * 1e3, x0 * 1e3, x0_ref * 1e3, 100 * rms);
  EXPECT_LE(surface, 0.03) << name << " t = " << p.t;
  EXPECT_LE(peak, 0.03) << name << " t = " << p.t;
  EXPECT_LE(std::abs(xp - xp_ref), 0.2e-3) << name << " t = " << p.t;
  EXPECT_LE(std::abs(x0 - x0_ref), 0.2e-3) << name << " t = " << p.t;
  EXPECT_LE(rms, 0.05) << name << " t = " << p.t;
}

void expect_temperatures(const WeinerBoley& ref, const CaseResult& two_d, const CaseResult& three_d) {
  for (const Profile& p : two_d.profiles) expect_temperature(ref, p, "2D");
  for (const Profile& p : three_d.profiles) expect_temperature(ref, p, "3D");
}

void expect_stresses(const WeinerBoley& ref, const CaseResult& c, const char* name) {
  std::printf("%s: %ld steps, max KE/SE %.4f\n", name, c.steps, c.max_ke_se);
  const std::string y = std::string(name) + " sigma_y", z = std::string(name) + " sigma_z";
  for (const Profile& p : c.profiles) {
    expect_stress(ref, p, p.sy, y.c_str());
    expect_stress(ref, p, p.sz, z.c_str());
  }
}

void expect_agreement(const WeinerBoley& ref, const CaseResult& two_d, const CaseResult& three_d) {
  for (std::size_t k = 0; k < std::size(kOutputTimes); ++k) {
    const Profile &a = two_d.profiles[k], &b = three_d.profiles[k];
    ASSERT_EQ(a.xc.size(), b.xc.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.xc.size(); ++i) {
      ASSERT_NEAR(a.xc[i], b.xc[i], 1e-12);
      worst = std::max({worst, std::abs(a.sy[i] - b.sy[i]), std::abs(a.sz[i] - b.sz[i])});
    }
    std::printf("t = %g s: max |sigma_2D - sigma_3D| = %.4f MPa = %.3f %% of the peak\n", a.t, worst * 1e-6,
                100 * worst / ref.peak_tension());
    EXPECT_LE(worst, 0.01 * ref.peak_tension()) << "t = " << a.t;
  }
}

}  // namespace

TEST_F(WeinerBoleyFe, TemperatureMatchesNeumannAwayFromTheFront) { expect_temperatures(ref_, *two_d_, *three_d_); }

TEST_F(WeinerBoleyFe, GeneralizedPlaneStrainStressMatchesReference) { expect_stresses(ref_, *two_d_, "2D"); }

TEST_F(WeinerBoleyFe, TiedHexSliceStressMatchesReference) { expect_stresses(ref_, *three_d_, "3D"); }

TEST_F(WeinerBoleyFe, TwoDAndThreeDAgree) { expect_agreement(ref_, *two_d_, *three_d_); }

// The automatic step meets the same criteria against the reference, with its audit inside the limits, in fewer
// steps than the deck's verified 1e-4 s (210 000).
TEST_F(WeinerBoleyFe, AutomaticStepMeetsTheSameCriteria) {
  std::printf("2D auto: max added mass %.3g\n", auto_->max_added_mass);
  EXPECT_LT(auto_->max_ke_se, 0.05);
  EXPECT_LT(auto_->max_added_mass, 1e9);
  EXPECT_LT(auto_->steps, two_d_->steps);
  for (const Profile& p : auto_->profiles) expect_temperature(ref_, p, "2D auto");
  expect_stresses(ref_, *auto_, "2D auto");
}

// The same cases by the implicit method (cases/weiner_boley_{2d,3d}_implicit.toml: backward-Euler heat, quasi-static
// Newton mechanics, adaptive steps up to 0.05 s) against the same criteria.
class WeinerBoleyFeImplicit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    two_d_ = new CaseResult(run_case("weiner_boley_2d_implicit.toml"));
    three_d_ = new CaseResult(run_case("weiner_boley_3d_implicit.toml"));
  }
  static void TearDownTestSuite() {
    delete two_d_;
    delete three_d_;
  }
  static CaseResult* two_d_;
  static CaseResult* three_d_;
  const WeinerBoley ref_{};
};
CaseResult* WeinerBoleyFeImplicit::two_d_ = nullptr;
CaseResult* WeinerBoleyFeImplicit::three_d_ = nullptr;

TEST_F(WeinerBoleyFeImplicit, TemperatureMatchesNeumannAwayFromTheFront) {
  expect_temperatures(ref_, *two_d_, *three_d_);
}

TEST_F(WeinerBoleyFeImplicit, GeneralizedPlaneStrainStressMatchesReference) {
  expect_stresses(ref_, *two_d_, "2D implicit");
}

TEST_F(WeinerBoleyFeImplicit, TiedHexSliceStressMatchesReference) { expect_stresses(ref_, *three_d_, "3D implicit"); }

TEST_F(WeinerBoleyFeImplicit, TwoDAndThreeDAgree) { expect_agreement(ref_, *two_d_, *three_d_); }
