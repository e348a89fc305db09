// SPDX-License-Identifier: MIT
// contact_billet_run CASE OUTDIR [key=value ...]: runs the billet with the mold contact through the test stepper
// (until the contact is wired into Simulation) and writes CSV for benchmarks/billet/plot_billet.py:
//   history.csv    t, shell thickness (solidus, liquidus) at the face centre and on the diagonal, forces, energies
//   perimeter.csv  per mold-side node at each output time: arc length, T, gap, contact pressure
//   cells.csv      cell centroids with T and σxx σyy σxy at the end
//   summary.txt    wall time, steps, ns per element-step, max KE/SE
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "contact/billet_probe.hpp"
#include "contact/contact_stepper.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/parallel/communicator.hpp"
#include <mpi.h>

using namespace meniscus;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 3) {
    std::cerr << "usage: contact_billet_run CASE OUTDIR [key=value ...]\n";
    return 2;
  }
  std::vector<std::string> overrides(argv + 3, argv + argc);
  const Case c = load_case(argv[1], overrides);
  const std::filesystem::path out = argv[2];
  std::filesystem::create_directories(out);
  test::ContactStepper s(c.deck, c.mesh);
  const Model& m = s.m;
  const double t_sol = m.thermal_materials[0].solidus, t_liq = m.thermal_materials[0].liquidus;
  const std::vector<int> face = test::symmetry_line(m, 0);
  std::vector<int> diag;  // nodes on x = y, outer first
  for (int i = 0; i < m.num_nodes; ++i)
    if (std::abs(m.x[i * 3] - m.x[i * 3 + 1]) < 1e-9) diag.push_back(i);
  std::sort(diag.begin(), diag.end(), [&](int p, int q) { return m.x[p * 3] > m.x[q * 3]; });

  std::ofstream hist(out / "history.csv"), perim(out / "perimeter.csv");
  hist << "t,face_solidus_mm,face_liquidus_mm,diag_solidus_mm,contact_fx,contact_fy,ferro_fx,ferro_fy,"
          "kinetic,strain,plastic_work,max_penetration_um,nodes_in_contact,contact_heat_rate,face_surface_T\n";
  perim << "t,node,x,y,arc_mm,T,gap_um,pressure_MPa\n";
  const MoldContact& mc = s.contacts.at(0);
  // Arc length along the mold side: order the contact nodes by angle-like parameter (x − y).
  std::vector<std::size_t> order(mc.nodes().size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::size_t i) { const int n = mc.nodes()[i]; return m.x[n * 3] - m.x[n * 3 + 1]; };
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return key(p) < key(q); });
  std::vector<double> arc(order.size(), 0.0);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int a = mc.nodes()[order[k - 1]], b = mc.nodes()[order[k]];
    arc[k] = arc[k - 1] + std::hypot(m.x[a * 3] - m.x[b * 3], m.x[a * 3 + 1] - m.x[b * 3 + 1]);
  }
  std::vector<double> times = c.deck.output.times;
  times.push_back(c.deck.time.end_time);
  std::size_t next_out = 0;
  double next_hist = 0.0, max_ratio = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  while (s.t < c.deck.time.end_time - 1e-12) {
    s.step();
    const double ke = s.kinetic_energy(), se = s.sums.strain_energy;
    if (s.t > 0.01 * c.deck.time.end_time) max_ratio = std::max(max_ratio, s.energy_ratio());
    if (s.t >= next_hist - 1e-12) {
      const auto& cs = mc.sums();
      const auto fp = test::pressure_resultant(m, s.t);
      std::vector<double> heat(m.num_nodes, 0.0);
      const double q = mc.add_heat(m, s.t, heat);
      hist << s.t << "," << 1e3 * test::isotherm_depth(m, face, t_sol) << ","
           << 1e3 * test::isotherm_depth(m, face, t_liq) << "," << 1e3 * test::isotherm_depth(m, diag, t_sol) << ","
           << cs.normal_force[0] + cs.friction_force[0] << "," << cs.normal_force[1] + cs.friction_force[1] << ","
           << fp[0] << "," << fp[1] << "," << ke << "," << se << "," << s.plastic_work << "," << 1e6 * cs.max_penetration << ","
           << cs.nodes_in_contact << "," << q << "," << m.T[face.front()] << "\n";
      next_hist += std::min(0.1, c.deck.time.end_time / 50.0);
    }
    if (next_out < times.size() && s.t >= times[next_out] - 1e-9) {
      for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const int n = mc.nodes()[i];
        perim << s.t << "," << n << "," << m.x[n * 3] << "," << m.x[n * 3 + 1] << "," << 1e3 * arc[k] << ","
              << m.T[n] << "," << 1e6 * mc.gap()[i] << "," << 1e-6 * mc.pressure()[i] << "\n";
      }
      ++next_out;
      std::cout << "t = " << s.t << " s, steps " << s.steps << ", face shell "
                << 1e3 * test::isotherm_depth(m, face, t_sol) << " mm, KE/(SE+Wp) " << s.energy_ratio()
                << std::endl;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream cells(out / "cells.csv");
  cells << "x,y,T,sxx,syy,sxy\n";
  for (const Block& b : m.blocks) {
    const int n = b.geometry.nodes;
    for (int cc = 0; cc < b.num_cells(); ++cc) {
      double x = 0, y = 0, T = 0;
      for (int a = 0; a < n; ++a) {
        const int node = b.cells_to_nodes[cc * n + a];
        x += m.x[node * 3] / n, y += m.x[node * 3 + 1] / n, T += m.T[node] / n;
      }
      const double* sg = &b.stress[cc * 6];
      cells << x << "," << y << "," << T << "," << sg[0] << "," << sg[1] << "," << sg[5] << "\n";
    }
  }
  std::ofstream sum(out / "summary.txt");
  sum << "cells " << m.num_cells << "\nsteps " << s.steps << "\nwall_s " << wall << "\nns_per_element_step "
      << 1e9 * wall / (static_cast<double>(s.steps) * m.num_cells) << "\nmax_ke_se " << max_ratio
      << "\nfriction_work " << mc.sums().friction_work << "\n";
  std::cout << std::ifstream(out / "summary.txt").rdbuf();
  MPI_Finalize();
  return 0;
}
