// SPDX-License-Identifier: MIT
// Small models for the implicit tests: distorted boxes with a J2 (Weiner–Boley-like) or a steel block, a
// displacement field and a temperature field that puts points in every regime.
#pragma once
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/implicit/sparse_matrix.hpp"
#include "meniscus/material/steel_properties.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/solver/build_model.hpp"
#include "support/test_decks.hpp"

namespace meniscus::test {

/// Box of n^dim cells, interior nodes moved by up to 20 % of a cell (the element tests' distortion).
inline Mesh distorted_box(int dim, int n, double length = 0.01, unsigned seed = 7) {
  BoxSpec s;
  s.dim = dim;
  s.cells = {n, n, n};
  s.length = {length, length, length};
  Mesh m = make_box_mesh(s);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-0.2 * length / n, 0.2 * length / n);
  for (int i = 0; i < m.num_nodes(); ++i) {
    bool interior = true;
    for (int d = 0; d < dim; ++d) {
      const double x = m.coordinates[i * 3 + d];
      interior = interior && x > 1e-12 && x < length * (1.0 - 1e-9);
    }
    if (interior)
      for (int d = 0; d < dim; ++d) m.coordinates[i * 3 + d] += r(rng);
  }
  return m;
}

/// J2 elastic–perfectly-plastic with E, σ_Y and ε_th falling with T (the Weiner–Boley shape), thermal data of a
/// steel-like solid that melts at 1494.4 °C.
inline MaterialConfig j2_material() {
  SimpleMaterial sm;
  sm.solidus = 1494.35;
  sm.liquidus = 1494.45;
  sm.latent_heat = 272e3;
  MaterialConfig m = make_material(sm, "j2");
  m.elastic.youngs_modulus = Table1D({1000.0, 1500.0}, {40e9, 20e9});
  m.elastic.poisson_ratio = Table1D(0.3);
  m.elastic.thermal_strain = Table1D({0.0, 1500.0}, {-3e-2, 0.0});
  m.yield_stress = Table1D({1000.0, 1494.4}, {20e6, 0.03e6});
  return m;
}

/// The paper's 0.27 %C steel with every table generated.
inline MaterialConfig steel_material() {
  MaterialConfig m;
  m.name = "steel";
  apply_steel_grade("paper_0.27C", m);
  resolve_steel_tables(m);
  return m;
}

struct ModelSpec {
  int dim = 2;
  int cells = 2;
  Integration integration = Integration::reduced;
  PlaneMode plane = PlaneMode::plane_strain;
  bool steel = false;
  bool skip_liquid = false;
};

inline Model make_model(const ModelSpec& s) {
  const Mesh mesh = distorted_box(s.dim, s.cells);
  Deck deck = make_deck(s.steel ? steel_material() : j2_material(), s.integration, s.plane);
  deck.blocks[0].skip_liquid = s.skip_liquid;
  deck.blocks[0].hourglass_stiffness = 0.05;
  return build_model(deck, mesh);
}

/// Temperatures from t_cold at x = 0 to t_hot at x = L (linear in x), and the points stress-free there.
inline void set_temperature_ramp(Model& m, double t_cold, double t_hot, double length = 0.01) {
  for (int i = 0; i < m.num_nodes; ++i) m.T[i] = t_cold + (t_hot - t_cold) * m.x[i * 3] / length;
  make_all_stress_free(m);
}

/// u = amplitude × (a smooth field with every strain component plus a random part), 3 per node.
inline std::vector<double> displacement_field(const Model& m, double amplitude, unsigned seed = 3,
                                              double length = 0.01) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-0.3, 0.3);
  std::vector<double> u(static_cast<std::size_t>(m.num_nodes) * 3, 0.0);
  for (int i = 0; i < m.num_nodes; ++i) {
    const double x = m.x[i * 3] / length, y = m.x[i * 3 + 1] / length, z = m.x[i * 3 + 2] / length;
    const double f[3] = {x + 0.4 * y * y - 0.2 * z, -0.6 * y + 0.3 * x * y + 0.1 * z, 0.5 * z - 0.3 * x};
    for (int d = 0; d < m.dim; ++d) u[i * 3 + d] = amplitude * length * (f[d] + r(rng));
  }
  return u;
}

/// The dense copy of a SparseMatrix (small test systems only).
inline std::vector<double> dense(const SparseMatrix& k) {
  const int n = k.size();
  std::vector<double> a(static_cast<std::size_t>(n) * n, 0.0);
  const auto& e = k.eigen();
  for (int j = 0; j < n; ++j)
    for (int p = e.outerIndexPtr()[j]; p < e.outerIndexPtr()[j + 1]; ++p)
      a[static_cast<std::size_t>(e.innerIndexPtr()[p]) * n + j] = e.valuePtr()[p];
  return a;
}

}  // namespace meniscus::test
