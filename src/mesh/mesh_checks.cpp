// SPDX-License-Identifier: MIT
// det J > 0 at the corners (and, for hex8, the Gauss points and centre) of every cell; see mesh_checks.hpp.
#include "meniscus/mesh/mesh_checks.hpp"

#include <cmath>
#include <fmt/format.h>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/facets.hpp"
#include "meniscus/mesh/reference_cell.hpp"

namespace meniscus {
namespace {

constexpr double degenerate_tolerance = 1e-10;

struct Worst {
  double det = 0.0;  ///< scaled det J at the worst point
  int point = 0;     ///< index into the check points
};

// Check points: corners first (0..2^d−1), then Gauss points ±1/√3, then the centre.
template <int D>
std::array<double, D> check_point(int p) {
  constexpr int corners = 1 << D;
  std::array<double, D> xi{};
  if (p == 2 * corners) return xi;  // centre
  const double s = p < corners ? 1.0 : 1.0 / std::sqrt(3.0);
  const int a = p % corners;
  for (int i = 0; i < D; ++i) xi[i] = s * shape::Reference<D>::xi[a][i];
  return xi;
}

std::string point_name(int dim, int p) {
  const int corners = 1 << dim;
  if (p < corners) return fmt::format("corner node {}", p);
  if (p < 2 * corners) return fmt::format("Gauss point {}", p - corners);
  return "centre";
}

double mean_edge_length(const Mesh& mesh, const std::int32_t* nodes) {
  const int nf = facets_per_cell(mesh.kind), npf = nodes_per_facet(mesh.kind);
  double sum = 0.0;
  int n = 0;
  for (int f = 0; f < nf; ++f) {  // every edge is visited twice in 3D; the mean is unaffected
    const auto local = local_facet_nodes(mesh.kind, f);
    for (int i = 0; i < npf; ++i) {
      const double* a = &mesh.coordinates[3 * nodes[local[i]]];
      const double* b = &mesh.coordinates[3 * nodes[local[(i + 1) % npf]]];
      sum += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      ++n;
      if (npf == 2) break;  // an edge facet is a single edge
    }
  }
  return sum / n;
}

template <int D, int N>
Worst worst_point(const Mesh& mesh, const std::int32_t* nodes) {
  double x[N * 3];
  for (int a = 0; a < N; ++a)
    for (int i = 0; i < 3; ++i) x[a * 3 + i] = mesh.coordinates[3 * nodes[a] + i];
  const double scale = std::pow(mean_edge_length(mesh, nodes), D);
  const int points = D == 2 ? 4 : 2 * (1 << D) + 1;  // quad4: corners suffice (det J affine)
  Worst w{INFINITY, 0};
  for (int p = 0; p < points; ++p) {
    const auto xi = check_point<D>(p);
    double dN[N * D], J[D][D];
    shape::reference_gradients<D>(xi.data(), dN);
    shape::jacobian<D>(x, dN, J);
    const double det = shape::determinant<D>(J) / scale;
    if (!(det >= w.det)) w = {det, p};  // also catches NaN (coincident nodes give scale 0)
  }
  return w;
}

Worst worst_point(const Mesh& mesh, const std::int32_t* nodes) {
  return mesh.kind == CellKind::quad4 ? worst_point<2, 4>(mesh, nodes) : worst_point<3, 8>(mesh, nodes);
}

}  // namespace

double min_scaled_jacobian(const Mesh& mesh, const std::int32_t* nodes) { return worst_point(mesh, nodes).det; }

void check_cells(const Mesh& mesh) {
  const int npc = nodes_per_cell(mesh.kind);
  for (const auto& b : mesh.blocks) {
    for (int c = 0; c < b.num_cells(mesh.kind); ++c) {
      const auto w = worst_point(mesh, b.cells_to_nodes.data() + c * npc);
      if (w.det > degenerate_tolerance) continue;
      const long long tag = c < static_cast<int>(b.source_ids.size()) ? b.source_ids[c] : -1;
      const char* what = std::isnan(w.det) || std::abs(w.det) <= degenerate_tolerance ? "degenerate" : "inverted";
      throw InputError(fmt::format(
          "mesh: {} {} cell in block '{}' (gmsh element {}, cell {} of the block): det J / l^{} = {:.3g} at {}",
          what, to_string(mesh.kind), b.name, tag, c, mesh.dim(), w.det, point_name(mesh.dim(), w.point)));
    }
  }
}

}  // namespace meniscus
