// SPDX-License-Identifier: MIT
// The implicit mechanics residual and tangent on whole (small) models, quad4 plane strain and generalized plane
// strain and hex8, full and reduced (Flanagan–Belytschko hourglass) integration, J2 and steel:
//  - the residual is minus the explicit internal force for the same state (a second implementation);
//  - the assembled tangent equals Richardson-extrapolated central differences of the residual (relative 1e-6),
//    with e_z as a DOF in generalized plane strain, and is symmetric;
//  - for an elastic state the residual is linear: r(u) = K u (the assembly, patterns and hourglass terms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "implicit/implicit_models.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"

using namespace meniscus;

namespace {

struct Config {
  std::string name;
  test::ModelSpec spec;
  double t_cold, t_hot;  ///< °C across x
  double amplitude;      ///< strain scale of the displacement field
  double dt;             ///< s
};

std::vector<Config> configs() {
  using test::ModelSpec;
  return {
      {"quad4 plane strain, reduced, J2", {2, 3, Integration::reduced, PlaneMode::plane_strain, false, false}, 1000, 1490, 2e-3, 0.1},
      {"quad4 plane strain, full, J2", {2, 3, Integration::full, PlaneMode::plane_strain, false, false}, 1000, 1490, 2e-3, 0.1},
      {"quad4 GPS, reduced, J2", {2, 3, Integration::reduced, PlaneMode::generalized_plane_strain, false, false}, 1100, 1480, 2e-3, 0.1},
      {"quad4 GPS, full, steel", {2, 3, Integration::full, PlaneMode::generalized_plane_strain, true, false}, 1250, 1480, 2e-3, 0.1},
      {"quad4 GPS, reduced, steel, liquid cells skipped", {2, 3, Integration::reduced, PlaneMode::generalized_plane_strain, true, true}, 1300, 1700, 2e-3, 0.1},
      {"hex8 reduced, J2", {3, 2, Integration::reduced, PlaneMode::plane_strain, false, false}, 1000, 1490, 2e-3, 0.1},
      {"hex8 full, steel", {3, 2, Integration::full, PlaneMode::plane_strain, true, false}, 1200, 1450, 2e-3, 0.5},
      {"hex8 reduced, steel, liquid cells skipped", {3, 2, Integration::reduced, PlaneMode::plane_strain, true, true}, 1400, 1750, 2e-3, 0.1},
  };
}

/// Cells whose every node is at or above the liquidus (skipped when the block says so).
int liquid_cells(const Model& m) {
  int count = 0;
  for (const Block& b : m.blocks) {
    const double liquidus = m.thermal_materials[b.thermal_material].liquidus;
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.num_cells(); ++c) {
      bool all = true;
      for (int a = 0; a < n; ++a) all = all && m.T[b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]] >= liquidus;
      count += all;
    }
  }
  return count;
}

/// Share of points whose last update was inelastic (plastic, liquid flow or creep).
double inelastic_share(const Model& m) {
  int total = 0, inelastic = 0;
  for (const Block& b : m.blocks)
    std::visit(
        [&](const auto& mp) {
          for (const auto& s : mp.new_state) {
            ++total;
            inelastic += s.law != ActiveLaw::elastic;
          }
        },
        b.material);
  return total ? double(inelastic) / total : 0.0;
}

}  // namespace

TEST(MechanicsImplicit, ResidualIsMinusTheExplicitInternalForce) {
  for (const Config& c : configs()) {
    Model m = test::make_model(c.spec);
    test::set_temperature_ramp(m, c.t_cold, c.t_hot);
    m.u = test::displacement_field(m, c.amplitude);
    m.out_of_plane.strain = c.spec.plane == PlaneMode::generalized_plane_strain ? 4e-4 : 0.0;
    std::fill(m.f.begin(), m.f.end(), 0.0);
    MechanicsSums sums;
    compute_internal_forces(m, c.dt, /*bulk_viscosity=*/0.0, sums);
    const MechanicsDofs dofs = mechanics_dofs(m);
    std::vector<double> r(dofs.size());
    const MechanicsAssembly a = assemble_mechanics(m, dofs, m.u, m.out_of_plane.strain, c.dt, r, nullptr);
    ASSERT_TRUE(a.converged) << c.name;
    double scale = 0.0, diff = 0.0;
    for (int i = 0; i < m.num_nodes; ++i)
      for (int d = 0; d < m.dim; ++d) {
        scale = std::max(scale, std::abs(m.f[i * 3 + d]));
        diff = std::max(diff, std::abs(r[dofs.dof(i, d)] + m.f[i * 3 + d]));
      }
    double gps_diff = 0.0;
    if (dofs.gps) gps_diff = std::abs(r[dofs.ez()] + sums.gps_force_terms.value()) / std::abs(r[dofs.ez()]);
    std::printf("%-50s max|f| %.3e N  max|r + f|/max|f| %.1e  e_z: %.1e  inelastic points %.0f %%, liquid cells %d\n",
                c.name.c_str(), scale, diff / scale, gps_diff, 100 * inelastic_share(m), liquid_cells(m));
    if (c.spec.skip_liquid) {
      EXPECT_GT(liquid_cells(m), 0) << c.name;
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(diff, 1e-14 * scale) << c.name;
    EXPECT_LE(gps_diff, 1e-13) << c.name;
  }
}

TEST(MechanicsImplicit, TangentMatchesFiniteDifferencesOfTheResidual) {
  for (const Config& c : configs()) {
    Model m = test::make_model(c.spec);
    test::set_temperature_ramp(m, c.t_cold, c.t_hot);
    const std::vector<double> u0 = test::displacement_field(m, c.amplitude);
    const double ez0 = c.spec.plane == PlaneMode::generalized_plane_strain ? 4e-4 : 0.0;
    const MechanicsDofs dofs = mechanics_dofs(m);
    SparseMatrix K = mechanics_matrix(m, dofs);
    std::vector<double> r(dofs.size());
    ASSERT_TRUE(assemble_mechanics(m, dofs, u0, ez0, c.dt, r, &K).converged) << c.name;
    const double inelastic = inelastic_share(m);
    const std::vector<double> k = test::dense(K);
    const int n = dofs.size();
    // columns by Richardson-extrapolated central differences
    const double h_cell = 0.01 / c.spec.cells;
    double worst = 0.0, largest = 0.0;
    for (double x : k) largest = std::max(largest, std::abs(x));
    std::vector<double> u = u0, rp(n), rm(n), rp2(n), rm2(n);
    for (int j = 0; j < n; ++j) {
      const bool is_ez = dofs.gps && j == dofs.ez();
      const double delta = is_ez ? 1e-9 : 1e-9 * h_cell;
      auto residual_at = [&](double h, std::vector<double>& out) {
        double ez = ez0;
        u = u0;
        if (is_ez)
          ez += h;
        else
          u[static_cast<std::size_t>(j / m.dim) * 3 + j % m.dim] += h;
        assemble_mechanics(m, dofs, u, ez, c.dt, out, nullptr);
      };
      residual_at(delta, rp);
      residual_at(-delta, rm);
      residual_at(0.5 * delta, rp2);
      residual_at(-0.5 * delta, rm2);
      for (int i = 0; i < n; ++i) {
        const double coarse = (rp[i] - rm[i]) / (2 * delta), fine = (rp2[i] - rm2[i]) / delta;
        const double fd = (4 * fine - coarse) / 3;
        worst = std::max(worst, std::abs(fd - k[static_cast<std::size_t>(i) * n + j]));
      }
    }
    const double asym = K.asymmetry();
    std::printf("%-50s %3d DOFs  |K_fd - K|/|K| %.2e  asymmetry %.1e  inelastic points %.0f %%\n", c.name.c_str(), n,
                worst / largest, asym, 100 * inelastic);
    EXPECT_LT(worst, 1e-6 * largest) << c.name;
    EXPECT_LT(asym, 1e-13) << c.name;
    EXPECT_GT(inelastic, 0.2) << c.name;  // the check sees the inelastic tangents, not only elastic ones
  }
}

TEST(MechanicsImplicit, ElasticResidualIsLinearInTheDisplacement) {
  for (const Config& c : configs()) {
    if (c.spec.steel) continue;  // the creep laws flow at any stress: no elastic range
    Model m = test::make_model(c.spec);
    test::set_temperature_ramp(m, c.t_cold, c.t_cold);  // uniform: no thermal mismatch inside a cell
    // strains ≈ 1e-5, far below yield (5e-4) yet far above the total form's cancellation against ε_th ≈ 1e-2
    const std::vector<double> u = test::displacement_field(m, 1e-5);
    const MechanicsDofs dofs = mechanics_dofs(m);
    SparseMatrix K = mechanics_matrix(m, dofs);
    const int n = dofs.size();
    std::vector<double> r(n), r0(n), x(n), ku(n);
    const double ez = dofs.gps ? 1e-7 : 0.0;
    // r(0) = 0 here; subtracting it keeps the check about linearity alone
    assemble_mechanics(m, dofs, std::vector<double>(u.size(), 0.0), 0.0, c.dt, r0, nullptr);
    assemble_mechanics(m, dofs, u, ez, c.dt, r, &K);
    EXPECT_EQ(inelastic_share(m), 0.0) << c.name;
    for (int i = 0; i < m.num_nodes; ++i)
      for (int d = 0; d < m.dim; ++d) x[dofs.dof(i, d)] = u[i * 3 + d];
    if (dofs.gps) x[dofs.ez()] = ez;
    K.multiply(x, ku);
    double scale = 0.0, diff = 0.0;
    for (int i = 0; i < n; ++i) {
      scale = std::max(scale, std::abs(r[i] - r0[i]));
      diff = std::max(diff, std::abs(r[i] - r0[i] - ku[i]));
    }
    EXPECT_LT(diff, 1e-11 * scale) << c.name;
  }
}
