// SPDX-License-Identifier: MIT
// Element tests: shape functions, lumped mass, patch tests (affine displacement → exact uniform strain and
// interior equilibrium), rigid motion → zero stress, hourglass modes resisted but orthogonal to linear fields,
// stability bound exact for a square.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/mesh/reference_cell.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/solver/build_model.hpp"
#include "support/test_decks.hpp"

using namespace meniscus;

namespace {

template <int D>
void check_partition_and_linear(const std::array<double, D>& p) {
  constexpr int n = shape::Reference<D>::nodes;
  double N[n], dN[n * D];
  shape::values<D>(p.data(), N);
  shape::reference_gradients<D>(p.data(), dN);
  double sum = 0.0, lin[D] = {}, dsum[D] = {};
  for (int a = 0; a < n; ++a) {
    sum += N[a];
    for (int d = 0; d < D; ++d) {
      lin[d] += N[a] * shape::Reference<D>::xi[a][d];
      dsum[d] += dN[a * D + d];
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  for (int d = 0; d < D; ++d) {
    EXPECT_NEAR(lin[d], p[d], 1e-15);  // linear fields interpolated exactly
    EXPECT_NEAR(dsum[d], 0.0, 1e-15);  // gradients of a constant vanish
  }
}

/// A box mesh with interior (and, in 3D, all non-corner) nodes moved randomly by up to 20 % of a cell.
Mesh distorted_box(int dim, int n) {
  BoxSpec s;
  s.dim = dim;
  s.cells = {n, n, n};
  Mesh m = make_box_mesh(s);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> r(-0.2 / n, 0.2 / n);
  for (int i = 0; i < m.num_nodes(); ++i) {
    bool interior = true;
    for (int d = 0; d < dim; ++d) {
      const double x = m.coordinates[i * 3 + d];
      interior = interior && x > 1e-9 && x < 1.0 - 1e-9;
    }
    if (interior)
      for (int d = 0; d < dim; ++d) m.coordinates[i * 3 + d] += r(rng);
  }
  return m;
}

struct PatchResult {
  double max_stress_error = 0.0, max_interior_force = 0.0, force_scale = 0.0;
};

/// Imposes u = A x + c and compares every cell stress with the elastic D:ε(A).
PatchResult patch(int dim, Integration integ, const double A[3][3], const double c[3]) {
  const Mesh mesh = distorted_box(dim, 4);
  test::SimpleMaterial sm;
  Deck deck = test::make_deck(test::make_material(sm), integ);
  Model m = build_model(deck, mesh);
  for (int i = 0; i < m.num_nodes; ++i)
    for (int r = 0; r < dim; ++r) {
      double v = c[r];
      for (int s = 0; s < dim; ++s) v += A[r][s] * m.x[i * 3 + s];
      m.u[i * 3 + r] = v;
    }
  MechanicsSums sums;
  compute_internal_forces(m, 1e-6, 0.0, sums);
  const double E = sm.youngs_modulus, nu = sm.poisson_ratio;
  const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  double eps[3][3] = {};
  for (int r = 0; r < dim; ++r)
    for (int s = 0; s < dim; ++s) eps[r][s] = 0.5 * (A[r][s] + A[s][r]);
  const double tr = eps[0][0] + eps[1][1] + eps[2][2];
  const double expect[6] = {lam * tr + 2 * mu * eps[0][0], lam * tr + 2 * mu * eps[1][1], lam * tr + 2 * mu * eps[2][2],
                            2 * mu * eps[1][2], 2 * mu * eps[0][2], 2 * mu * eps[0][1]};
  PatchResult res;
  const Block& b = m.blocks[0];
  for (int cell = 0; cell < b.num_cells(); ++cell)
    for (int k = 0; k < 6; ++k)
      res.max_stress_error = std::max(res.max_stress_error, std::abs(b.stress[cell * 6 + k] - expect[k]));
  for (int i = 0; i < m.num_nodes; ++i) {
    bool interior = true;
    for (int d = 0; d < dim; ++d) interior = interior && m.x[i * 3 + d] > 1e-9 && m.x[i * 3 + d] < 1 - 1e-9;
    for (int d = 0; d < dim; ++d) {
      res.force_scale = std::max(res.force_scale, std::abs(m.f[i * 3 + d]));
      if (interior) res.max_interior_force = std::max(res.max_interior_force, std::abs(m.f[i * 3 + d]));
    }
  }
  return res;
}

}  // namespace

TEST(Shape, PartitionOfUnityAndLinearCompleteness) {
  check_partition_and_linear<2>({0.3, -0.7});
  check_partition_and_linear<2>({-1.0, 1.0});
  check_partition_and_linear<3>({0.1, 0.5, -0.9});
}

TEST(Geometry, LumpedWeightsSumToVolumeOnDistortedMeshes) {
  for (int dim : {2, 3}) {
    const Mesh mesh = distorted_box(dim, 3);
    const ElementGeometry g = build_element_geometry(mesh, mesh.blocks[0], Integration::full);
    double V = 0.0, W = 0.0;
    for (int c = 0; c < g.cells; ++c) {
      V += g.volume[c];
      for (int a = 0; a < g.nodes; ++a) W += g.lumped_weight[c * g.nodes + a];
    }
    EXPECT_NEAR(V, 1.0, 1e-12) << dim << "D";  // the box is the unit square/cube
    EXPECT_NEAR(W, 1.0, 1e-12) << dim << "D";
  }
}

TEST(Patch, AffineDisplacementGivesExactUniformStressAndInteriorEquilibrium) {
  const double A[3][3] = {{1e-3, 2e-4, -3e-4}, {-1e-4, -5e-4, 4e-4}, {2e-4, 1e-4, 7e-4}};
  const double c[3] = {1e-3, -2e-3, 5e-4};
  for (int dim : {2, 3})
    for (Integration integ : {Integration::full, Integration::reduced}) {
      const PatchResult r = patch(dim, integ, A, c);
      const double sigma_scale = 200e9 * 1e-3;
      EXPECT_LT(r.max_stress_error, 1e-9 * sigma_scale) << dim << "D " << (integ == Integration::full ? "full" : "reduced");
      EXPECT_LT(r.max_interior_force, 1e-9 * r.force_scale) << dim << "D " << (integ == Integration::full ? "full" : "reduced");
    }
}

TEST(Patch, RigidMotionGivesZeroStress) {
  // Infinitesimal rigid motion: u = c + W x with W skew.
  const double W[3][3] = {{0, -1e-4, 2e-4}, {1e-4, 0, -3e-4}, {-2e-4, 3e-4, 0}};
  const double c[3] = {0.1, -0.2, 0.3};
  for (int dim : {2, 3})
    for (Integration integ : {Integration::full, Integration::reduced}) {
      const PatchResult r = patch(dim, integ, W, c);
      EXPECT_LT(r.max_stress_error, 1e-9 * 200e9 * 1e-4);
    }
}

TEST(Hourglass, ModeIsResistedOnlyWithReducedIntegrationStabilisation) {
  // One square cell, u_x = h_a (the ξη pattern): zero strain at the single point, so only the hourglass
  // control resists it; its energy must be positive and scale with the coefficient.
  BoxSpec s;
  s.cells = {1, 1, 1};
  const Mesh mesh = make_box_mesh(s);
  test::SimpleMaterial sm;
  double energy[2];
  for (int k = 0; k < 2; ++k) {
    Deck deck = test::make_deck(test::make_material(sm), Integration::reduced);
    deck.blocks[0].hourglass_stiffness = k == 0 ? 0.05 : 0.1;
    Model m = build_model(deck, mesh);
    const double pattern[4] = {1, -1, 1, -1};
    for (int a = 0; a < 4; ++a) m.u[m.blocks[0].cells_to_nodes[a] * 3] = 1e-4 * pattern[a];
    MechanicsSums sums;
    compute_internal_forces(m, 1e-6, 0.0, sums);
    EXPECT_NEAR(sums.strain_energy, 0.0, 1e-20);  // the mean strain does not see the mode
    energy[k] = sums.hourglass_energy;
    double fdotu = 0.0;  // the force opposes the mode
    for (int i = 0; i < m.num_nodes * 3; ++i) fdotu += m.f[i] * m.u[i];
    EXPECT_LT(fdotu, 0.0);
  }
  EXPECT_GT(energy[0], 0.0);
  EXPECT_NEAR(energy[1] / energy[0], 2.0, 1e-12);
}

TEST(StableStep, IronsBoundIsExactForSquareQuad) {
  // Square cells, lumped mass, one-point integration: the highest mode (u_x = (−1)^i, u_y = (−1)^j) has
  // ω² = 8(λ+μ)/(ρh²) (derivation in docs/verification.md); hourglass control off to isolate it.
  BoxSpec s;
  s.cells = {4, 4, 1};
  s.length = {4e-3, 4e-3, 1.0};
  const Mesh mesh = make_box_mesh(s);
  test::SimpleMaterial sm;
  Deck deck = test::make_deck(test::make_material(sm), Integration::reduced);
  deck.blocks[0].hourglass_stiffness = 0.0;
  Model m = build_model(deck, mesh);
  MechanicsSums sums;
  compute_internal_forces(m, 0.0, 0.0, sums);
  const double E = sm.youngs_modulus, nu = sm.poisson_ratio, h = 1e-3;
  const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double omega = std::sqrt(8 * (lam + mu) / (sm.density * h * h));
  EXPECT_NEAR(sums.stable.dt, 2.0 / omega, 1e-12 * 2.0 / omega);
}
