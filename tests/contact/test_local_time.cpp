// SPDX-License-Identifier: MIT
// Local time (paper §6.2, eq. 29): a 3D piece of strand whose sections enter the mold one after the other
// reproduces the history of the 2D slice, shifted by each section's t_in = (z_lead − z)/V_c.
//   - A column (a 6 mm strip from a mirror plane to the mold face, extruded 50 mm in 2 mm layers) cooled by the
//     mold from each layer's t_in: T of the layers more than 15 mm from the ends (the paper's end effects) within
//     1 °C of the slice's at t − t_in. Its stresses are not compared: the sections share their liquid, whose
//     pressure evens out along the column, and curl, which generalized plane strain forbids (docs/funnel.md).
//   - A stack of one-cell slices (each with tied faces, generalized plane strain like the slice), one per z: contact
//     force, friction, gap heat and a ferrostatic load all by local time; T within 1 °C and the tangential stress σy
//     within 1 % of the slice's peak at t − t_in.
//   - A free hex column under a ferrostatic load by local time gains the momentum Σ_a A_a ρ g V_c (t − t_in,a)²/2.
// Without the shift the same sections differ by more than 10 °C, so the comparisons see the local time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/input/parse_deck.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

constexpr double L = 0.006, h = 0.5e-3, ell = 0.05, vc = 0.1, t_end = 3.0;
constexpr int nx = 12;

MechanicalBc bc(const std::string& group, MechanicalBcKind kind, int axis) {
  MechanicalBc b;
  b.group = group;
  b.kind = kind;
  if (axis >= 0) b.components[axis] = true;
  return b;
}

/// 0.27 %C steel from 1540 °C against a flat mold at x = L (the rectangle form without taper), h0 = 2000 W/m² K,
/// friction 0.1; y fixed on ymin. `leading_edge` > 0: 3D local time with that leading edge.
Deck steel_deck(const std::string& name, double leading_edge) {
  const auto dir = std::filesystem::temp_directory_path() / "meniscus_local_time";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".toml");
  std::ofstream(file) << "[mesh]\nfile = \"" MENISCUS_SOURCE_DIR "/meshes/unit_square.geo\"\n"
                      << "[material.steel]\nmodel = \"steel\"\ngrade = \"paper_0.27C\"\n"
                      << "[[block]]\ngroup = \"body\"\nmaterial = \"steel\"\nskip_liquid = false\n"
                      << "[initial]\ntemperature = 1540.0\n"
                      << "[[contact]]\ngroup = \"xmax\"\ncasting_speed = 0.1\nh0 = 2000.0\n"
                      << (leading_edge > 0.0 ? "leading_edge = " + std::to_string(leading_edge) + "\n" : "")
                      << "[contact.rectangle]\nhalf_width_x = 0.006\nhalf_width_y = 1.0\n"
                      << "[time]\nend = 5.0\ntarget_dt = 1.0e-4\n";
  Deck d = parse_deck(file);
  d.blocks[0].plane_given = false;
  d.mechanical_bcs = {bc("ymin", MechanicalBcKind::fixed, 1)};
  return d;
}

/// The slice's history, every step: nodal T along x (at y = 0) and the cells' stress component `sc`.
struct History {
  std::vector<double> times{0.0};
  std::vector<std::vector<double>> temps{std::vector<double>(nx + 1, 1540.0)}, sigma{std::vector<double>(nx, 0.0)};
  double peak = 0.0;
  /// Linear in time; index i of a node (temps) or cell (sigma) along x.
  double at(const std::vector<std::vector<double>>& hist, double t, int i) const {
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - times.begin()), 1, times.size() - 1);
    const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
    return hist[k - 1][i] + w * (hist[k][i] - hist[k - 1][i]);
  }
};

History run_slice(const Deck& d, int sc, const Mesh& mesh) {
  Simulation slice(d, mesh, Communicator::world());
  slice.initialize();
  std::vector<int> nodes(nx + 1, -1);
  for (int i = 0; i < slice.model().num_nodes; ++i)
    if (slice.model().x[i * 3 + 1] == 0.0) nodes[std::lround(slice.model().x[i * 3] / L * nx)] = i;
  History hist;
  while (slice.time() < t_end - 1e-12) {
    slice.step(t_end);
    const Model& m = slice.model();
    hist.times.push_back(slice.time());
    hist.temps.emplace_back();
    for (int n : nodes) hist.temps.back().push_back(m.T[n]);
    hist.sigma.emplace_back();
    for (int c = 0; c < nx; ++c) {
      hist.sigma.back().push_back(m.blocks[0].stress[c * 6 + sc]);
      hist.peak = std::max(hist.peak, std::abs(hist.sigma.back().back()));
    }
  }
  return hist;
}

/// max |T − T_slice(t − t_in(z))| over the nodes at y = 0 with z in [z_lo, z_hi], and the same without the shift.
std::array<double, 2> temperature_error(const Model& m, const History& s, double z_lo, double z_hi) {
  std::array<double, 2> e{};
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* X = &m.x[static_cast<std::size_t>(i) * 3];
    if (X[1] != 0.0 || X[2] < z_lo - 1e-12 || X[2] > z_hi + 1e-12) continue;
    const int ix = static_cast<int>(std::lround(X[0] / L * nx));
    e[0] = std::max(e[0], std::abs(m.T[i] - s.at(s.temps, t_end - (ell - X[2]) / vc, ix)));
    e[1] = std::max(e[1], std::abs(m.T[i] - s.at(s.temps, t_end, ix)));
  }
  return e;
}

TEST(LocalTime, ColumnTemperatureIsTheSliceHistoryShiftedByTheEntryTime) {
  Deck slice = steel_deck("slice", 0.0), column = steel_deck("column", ell);
  for (Deck* d : {&slice, &column}) d->mechanical_bcs.push_back(bc("xmin", MechanicalBcKind::fixed, 0));
  slice.blocks[0].plane = PlaneMode::generalized_plane_strain;
  const History s = run_slice(slice, 1, make_box_mesh(BoxSpec{{nx, 1, 1}, {L, h, 1}, {0, 0, 0}, 2}));
  const Mesh mesh = make_box_mesh(BoxSpec{{nx, 1, 25}, {L, h, ell}, {0, 0, 0}, 3});
  Simulation sim(column, mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < t_end - 1e-12) sim.step(t_end);
  const auto [dT, dT_unshifted] = temperature_error(sim.model(), s, 0.015, ell - 0.015);
  std::printf("column: dT %.4f C (unshifted %.1f C)\n", dT, dT_unshifted);
  EXPECT_LT(dT, 1.0);
  EXPECT_GT(dT_unshifted, 10.0) << "the layers must differ enough for the shift to matter";
}

/// nz separate one-cell hex slices along z (no shared nodes), slice k at z ∈ [k ℓ/nz, k ℓ/nz + dz], with the box
/// groups merged (xmin, xmax, ymin) and per slice its own top, back and front ("ymax_k", "zmin_k", "zmax_k").
Mesh stack_mesh(int nz, double dz) {
  Mesh out;
  out.kind = CellKind::hex8;
  out.blocks.push_back(CellBlock{"body", 0, {}, {}});
  for (int k = 0; k < nz; ++k) {
    const Mesh one = make_box_mesh(BoxSpec{{nx, 1, 1}, {L, h, dz}, {0, 0, ell * k / nz}, 3});
    const int n0 = out.num_nodes(), c0 = out.num_cells();
    out.coordinates.insert(out.coordinates.end(), one.coordinates.begin(), one.coordinates.end());
    for (std::size_t i = 0; i < one.node_source_ids.size(); ++i) out.node_source_ids.push_back(n0 + 1 + static_cast<std::int64_t>(i));
    for (int v : one.blocks[0].cells_to_nodes) out.blocks[0].cells_to_nodes.push_back(n0 + v);
    for (int c = 0; c < one.num_cells(); ++c) out.blocks[0].source_ids.push_back(c0 + c + 1);
    for (const FacetSet& f : one.facet_sets) {
      const bool own = f.name == "ymax" || f.name == "zmin" || f.name == "zmax";
      const std::string name = own ? f.name + "_" + std::to_string(k) : f.name;
      FacetSet* dst = nullptr;
      for (FacetSet& g : out.facet_sets) if (g.name == name) dst = &g;
      if (!dst) dst = &out.facet_sets.emplace_back(FacetSet{name, {}, {}});
      for (int v : f.facets_to_nodes) dst->facets_to_nodes.push_back(n0 + v);
      for (int c : f.facets_to_cells) dst->facets_to_cells.push_back(c0 + c);
    }
  }
  for (const FacetSet& f : out.facet_sets) {
    NodeSet s{f.name, f.facets_to_nodes};
    std::sort(s.nodes.begin(), s.nodes.end());
    s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
    out.node_sets.push_back(std::move(s));
  }
  return out;
}

TEST(LocalTime, SlicesEnteringOneAfterTheOtherFollowTheSliceHistoryShiftedByTheEntryTime) {
  // The slice is the paper's 2D model: one layer of hexes with tied faces (generalized plane strain in z by the tie,
  // in y by the tie on ymax), x = 0 the liquid side with the ferrostatic load p = ρ g V_c t (7000 kg/m³; 0.02 MPa
  // at 3 s: a larger load would exceed what the weak liquid of such a slice holds before the shell forms, and make
  // it flow). The stack is 20 of them along z, slice k entering at (ℓ − z)/V_c.
  const int nz = 20;
  const double dz = 0.25e-3;  // within a slice t_in varies by dz/V_c = 2.5 ms
  auto deck = [&](const std::string& name, int slices, double lead) {
    Deck d = steel_deck(name, lead);
    MechanicalBc p = bc("xmin", MechanicalBcKind::pressure, -1);
    p.value = Table1D({0.0, 1e6}, {0.0, 7000.0 * 9.81 * vc * 1e6});
    if (lead > 0.0) p.local_time = LocalTime{true, vc, lead};
    d.mechanical_bcs.push_back(p);
    for (int k = 0; k < slices; ++k) {
      const std::string n = std::to_string(k);
      d.mechanical_bcs.push_back(bc("ymax_" + n, MechanicalBcKind::tie, 1));
      d.mechanical_bcs.push_back(bc("zmin_" + n, MechanicalBcKind::fixed, 2));
      d.mechanical_bcs.push_back(bc("zmax_" + n, MechanicalBcKind::tie, 2));
    }
    return d;
  };
  const History s = run_slice(deck("slice_hex", 1, 0.0), 1, stack_mesh(1, dz));
  const Mesh mesh = stack_mesh(nz, dz);
  Simulation sim(deck("stack", nz, ell), mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < t_end - 1e-12) sim.step(t_end);
  const Model& m = sim.model();
  const auto [dT, dT_unshifted] = temperature_error(m, s, 0.0, ell);
  double ds = 0.0;
  const Block& b = m.blocks[0];
  for (int c = 0; c < b.num_cells(); ++c) {
    double cx = 0.0, cz = 0.0;
    for (int a = 0; a < 8; ++a) {
      cx += m.x[static_cast<std::size_t>(b.cells_to_nodes[c * 8 + a]) * 3] / 8;
      cz += m.x[static_cast<std::size_t>(b.cells_to_nodes[c * 8 + a]) * 3 + 2] / 8;
    }
    ds = std::max(ds, std::abs(b.stress[c * 6 + 1] - s.at(s.sigma, t_end - (ell - cz) / vc, static_cast<int>(cx / L * nx))));
  }
  std::printf("stack: dT %.4f C (unshifted %.1f C), d sigma_y %.4f MPa = %.2f %% of the peak %.3f MPa\n", dT,
              dT_unshifted, 1e-6 * ds, 100.0 * ds / s.peak, 1e-6 * s.peak);
  EXPECT_LT(dT, 1.0);
  EXPECT_LT(ds, 0.01 * s.peak);
  EXPECT_GT(dT_unshifted, 10.0);
}

TEST(LocalTime, FerrostaticLoadByLocalTimeGivesTheImpulseOfEachNodesOwnHistory) {
  // A free elastic column (no other condition, physical masses, a fixed step): its momentum is the impulse of the
  // load, Σ_a F_a(t − t_in,a) summed over the steps, with F_a = A_a ρ g V_c (t − t_in,a) for t > t_in,a and the
  // node's lumped area A_a (the areas of the facets around it, a quarter each). Exact for the central difference.
  const Mesh mesh = make_box_mesh(BoxSpec{{2, 2, 10}, {0.002, 0.002, 0.02}, {0, 0, 0}, 3});
  test::SimpleMaterial mat;
  Deck d = test::make_deck(test::make_material(mat));
  MechanicalBc p = bc("xmin", MechanicalBcKind::pressure, -1);
  const double rho_g = 7000.0 * 9.81, v = 0.1, lead = 0.02;
  p.value = Table1D({0.0, 1e6}, {0.0, rho_g * v * 1e6});
  p.local_time = LocalTime{true, v, lead};
  d.mechanical_bcs = {p};
  d.time.fixed_dt = 1e-7;
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  // Lumped areas of the xmin nodes: every facet gives a quarter of its area to each of its nodes.
  const FacetSet& f = *mesh.find_facet_set("xmin");
  std::vector<double> area(m.num_nodes, 0.0);
  for (std::size_t k = 0; k < f.facets_to_cells.size(); ++k)
    for (int a = 0; a < 4; ++a) area[f.facets_to_nodes[k * 4 + a]] += 0.001 * 0.002 / 4;
  double impulse = 0.0, impulse_no_shift = 0.0;
  for (int n = 0; n < 20000; ++n) {  // 2 ms: the column's nodes enter over 0.2 s, so only the first layers load
    // v^{n+½} = v^{n−½} + Δt F(t_n)/m: the momentum after the step holds the loads up to the step's start.
    const double t = s.time();
    s.step();
    for (int i = 0; i < m.num_nodes; ++i) {
      const double tin = (lead - m.x[i * 3 + 2]) / v;
      impulse += area[i] * rho_g * v * std::max(0.0, t - tin) * s.last_dt();
      impulse_no_shift += area[i] * rho_g * v * t * s.last_dt();
    }
  }
  double momentum = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) momentum += m.mass[i] * m.v[i * 3];
  std::printf("ferrostatic by local time: momentum %.6e, impulse %.6e (without local time %.6e) N s\n", momentum,
              impulse, impulse_no_shift);
  EXPECT_NEAR(momentum, impulse, 1e-6 * impulse);
  EXPECT_GT(impulse_no_shift, 2.0 * impulse);
}

}  // namespace
}  // namespace meniscus
