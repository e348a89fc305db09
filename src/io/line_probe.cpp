// SPDX-License-Identifier: MIT
// Locating probe points in the mesh (bucket grid + Newton on the isoparametric map) and writing probe CSVs.
#include "meniscus/io/line_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/reference_cell.hpp"

namespace meniscus {
namespace {

using Vec3 = std::array<double, 3>;
constexpr double inside_tolerance = 1e-9;  // in reference coordinates

/// Cells binned by bounding box on a uniform grid of about one cell per bucket.
class CellGrid {
 public:
  explicit CellGrid(const Mesh& mesh) : mesh_(mesh), dim_(mesh.dim()) {
    const int npc = nodes_per_cell(mesh.kind);
    for (const auto& b : mesh.blocks)
      for (int c = 0; c < b.num_cells(mesh.kind); ++c) cells_.push_back(b.cells_to_nodes.data() + c * npc);
    lo_.fill(INFINITY);
    hi_.fill(-INFINITY);
    boxes_.resize(cells_.size());
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      auto& [blo, bhi] = boxes_[c];
      blo.fill(INFINITY);
      bhi.fill(-INFINITY);
      for (int a = 0; a < npc; ++a)
        for (int d = 0; d < 3; ++d) {
          const double x = mesh.coordinates[3 * cells_[c][a] + d];
          blo[d] = std::min(blo[d], x);
          bhi[d] = std::max(bhi[d], x);
        }
      double size = 0.0;
      for (int d = 0; d < dim_; ++d) size = std::max(size, bhi[d] - blo[d]);
      for (int d = 0; d < 3; ++d) {  // a little slack so points on a facet find both neighbours
        blo[d] -= 1e-9 * size;
        bhi[d] += 1e-9 * size;
        lo_[d] = std::min(lo_[d], blo[d]);
        hi_[d] = std::max(hi_[d], bhi[d]);
      }
    }
    // Buckets per axis ∝ the extent, about as many buckets as cells in all.
    double volume = 1.0;
    for (int d = 0; d < dim_; ++d) volume *= std::max(hi_[d] - lo_[d], 1e-300);
    const double cell_side = std::pow(volume / std::max<std::size_t>(cells_.size(), 1), 1.0 / dim_);
    for (int d = 0; d < 3; ++d)
      n_[d] = d < dim_ ? std::clamp(static_cast<int>((hi_[d] - lo_[d]) / cell_side), 1, 4096) : 1;
    std::vector<int> count(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    for_each_bucket_pair([&](std::size_t, int b) { ++count[b + 1]; });
    for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
    offsets_ = count;
    members_.resize(static_cast<std::size_t>(offsets_.back()));
    for_each_bucket_pair([&](std::size_t c, int b) { members_[count[b]++] = static_cast<std::int32_t>(c); });
  }

  /// The first cell (lowest index) that holds p, with its shape-function weights.
  std::optional<ProbePoint> locate(const Vec3& p) const {
    int b[3];
    for (int d = 0; d < 3; ++d) {
      if (d < dim_ && (p[d] < lo_[d] || p[d] > hi_[d])) return std::nullopt;
      b[d] = d < dim_ ? std::clamp(static_cast<int>((p[d] - lo_[d]) / (hi_[d] - lo_[d]) * n_[d]), 0, n_[d] - 1) : 0;
    }
    const int bucket = (b[2] * n_[1] + b[1]) * n_[0] + b[0];
    for (int k = offsets_[bucket]; k < offsets_[bucket + 1]; ++k) {  // members are in increasing cell order
      const auto c = static_cast<std::size_t>(members_[k]);
      bool in_box = true;
      for (int d = 0; d < dim_; ++d) in_box = in_box && p[d] >= boxes_[c].first[d] && p[d] <= boxes_[c].second[d];
      if (!in_box) continue;
      if (auto point = dim_ == 2 ? invert<2, 4>(c, p) : invert<3, 8>(c, p)) return point;
    }
    return std::nullopt;
  }

 private:
  template <class F>
  void for_each_bucket_pair(F&& f) const {
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      int b0[3], b1[3];
      for (int d = 0; d < 3; ++d) {
        const double scale = n_[d] / std::max(hi_[d] - lo_[d], 1e-300);
        b0[d] = std::clamp(static_cast<int>((boxes_[c].first[d] - lo_[d]) * scale), 0, n_[d] - 1);
        b1[d] = std::clamp(static_cast<int>((boxes_[c].second[d] - lo_[d]) * scale), 0, n_[d] - 1);
      }
      for (int k = b0[2]; k <= b1[2]; ++k)
        for (int j = b0[1]; j <= b1[1]; ++j)
          for (int i = b0[0]; i <= b1[0]; ++i) f(c, (k * n_[1] + j) * n_[0] + i);
    }
  }

  /// Newton on x(ξ) = p: J(ξ) δξ = p − x(ξ). Converges in one step on affine cells, a few on distorted ones.
  template <int D, int N>
  std::optional<ProbePoint> invert(std::size_t c, const Vec3& p) const {
    double x[N * 3];
    for (int a = 0; a < N; ++a)
      for (int d = 0; d < 3; ++d) x[a * 3 + d] = mesh_.coordinates[3 * cells_[c][a] + d];
    std::array<double, D> xi{};
    double n[N], dn[N * D];
    for (int it = 0; it < 30; ++it) {
      shape::values<D>(xi.data(), n);
      shape::reference_gradients<D>(xi.data(), dn);
      std::array<double, D> r{};
      for (int a = 0; a < N; ++a)
        for (int d = 0; d < D; ++d) r[d] += n[a] * x[a * 3 + d];
      for (int d = 0; d < D; ++d) r[d] = p[d] - r[d];
      double j[D][D];
      shape::jacobian<D>(x, dn, j);
      const std::array<double, D> step = solve(j, r);
      double change = 0.0;
      for (int d = 0; d < D; ++d) {
        xi[d] = std::clamp(xi[d] + step[d], -2.0, 2.0);  // keep a diverging guess near the cell
        change = std::max(change, std::abs(step[d]));
      }
      if (change < 1e-14) break;
    }
    for (int d = 0; d < D; ++d)
      if (!(std::abs(xi[d]) <= 1.0 + inside_tolerance)) return std::nullopt;
    shape::values<D>(xi.data(), n);
    ProbePoint out;
    out.x = p;
    out.cell = static_cast<std::int32_t>(c);
    for (int a = 0; a < N; ++a) {
      out.nodes[a] = cells_[c][a];
      out.weights[a] = n[a];
    }
    return out;
  }

  static std::array<double, 2> solve(const double (&j)[2][2], const std::array<double, 2>& r) {
    const double det = shape::determinant<2>(j);
    return {(j[1][1] * r[0] - j[0][1] * r[1]) / det, (j[0][0] * r[1] - j[1][0] * r[0]) / det};
  }
  static std::array<double, 3> solve(const double (&j)[3][3], const std::array<double, 3>& r) {
    const double det = shape::determinant<3>(j);  // Cramer's rule: column d replaced by r
    std::array<double, 3> out{};
    for (int d = 0; d < 3; ++d) {
      double m[3][3];
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) m[i][k] = k == d ? r[i] : j[i][k];
      out[d] = shape::determinant<3>(m) / det;
    }
    return out;
  }

  const Mesh& mesh_;
  int dim_;
  std::vector<const std::int32_t*> cells_;
  std::vector<std::pair<Vec3, Vec3>> boxes_;
  Vec3 lo_{}, hi_{};
  int n_[3] = {1, 1, 1};
  std::vector<int> offsets_;
  std::vector<std::int32_t> members_;
};

}  // namespace

LineProbes::LineProbes(const Mesh& mesh, const std::vector<ProbeConfig>& configs)
    : nodes_per_cell_(nodes_per_cell(mesh.kind)) {
  const CellGrid grid(mesh);
  double extent = 0.0;
  for (double x : mesh.coordinates) extent = std::max(extent, std::abs(x));
  for (const auto& cfg : configs) {
    const std::string where = cfg.where.file.empty() ? "probe" : cfg.where.str();
    if (cfg.points < 1) throw InputError(fmt::format("{}: probe '{}' needs at least 1 point", where, cfg.name));
    if (cfg.name.empty() || cfg.name.find_first_of("/\\") != std::string::npos)
      throw InputError(fmt::format("{}: probe name '{}' must be a plain file name", where, cfg.name));
    Probe probe{cfg.name, {}};
    for (int i = 0; i < cfg.points; ++i) {
      const double s = cfg.points == 1 ? 0.0 : static_cast<double>(i) / (cfg.points - 1);
      Vec3 p{};
      for (int d = 0; d < 3; ++d) p[d] = cfg.start[d] + s * (cfg.end[d] - cfg.start[d]);
      if (mesh.dim() == 2 && std::abs(p[2]) > 1e-12 * std::max(extent, 1.0))
        throw InputError(fmt::format("{}: probe '{}' point {} has z = {:.6g}; a 2D mesh lies in z = 0", where,
                                     cfg.name, i, p[2]));
      auto located = grid.locate(p);
      if (!located)
        throw InputError(fmt::format("{}: probe '{}' point {} ({:.6g}, {:.6g}, {:.6g}) m is outside the mesh", where,
                                     cfg.name, i, p[0], p[1], p[2]));
      located->distance = std::hypot(p[0] - cfg.start[0], p[1] - cfg.start[1], p[2] - cfg.start[2]);
      probe.points.push_back(*located);
    }
    probes_.push_back(std::move(probe));
  }
}

std::vector<double> LineProbes::sample(int p, const FieldView& f, bool on_cells) const {
  const auto& points = probes_.at(static_cast<std::size_t>(p)).points;
  const auto nc = static_cast<std::size_t>(f.components);
  std::vector<double> out(points.size() * nc, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& pt = points[i];
    for (std::size_t c = 0; c < nc; ++c) {
      if (on_cells) {
        out[i * nc + c] = f.values[static_cast<std::size_t>(pt.cell) * nc + c];
        continue;
      }
      double v = 0.0;
      for (int a = 0; a < nodes_per_cell_; ++a) v += pt.weights[a] * f.values[static_cast<std::size_t>(pt.nodes[a]) * nc + c];
      out[i * nc + c] = v;
    }
  }
  return out;
}

void LineProbes::write(const std::filesystem::path& dir, int output_index, double time,
                       std::span<const FieldView> node_fields, std::span<const FieldView> cell_fields) const {
  const auto folder = dir / "probes";
  std::filesystem::create_directories(folder);
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    std::string header = "distance_m,x,y,z";
    std::vector<std::vector<double>> columns;  // per field: points × components
    std::vector<int> widths;
    auto add = [&](const FieldView& f, bool on_cells) {
      for (const auto& n : component_names(f.name, f.components)) header += "," + n;
      columns.push_back(sample(static_cast<int>(p), f, on_cells));
      widths.push_back(f.components);
    };
    for (const auto& f : node_fields) add(f, false);
    for (const auto& f : cell_fields) add(f, true);

    const auto file = folder / fmt::format("{}_{:06d}.csv", probes_[p].name, output_index);
    std::ofstream out(file);
    out << header << "\n";
    const auto& points = probes_[p].points;
    for (std::size_t i = 0; i < points.size(); ++i) {
      out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}", points[i].distance, points[i].x[0], points[i].x[1],
                         points[i].x[2]);
      for (std::size_t k = 0; k < columns.size(); ++k)
        for (int c = 0; c < widths[k]; ++c) out << fmt::format(",{:.17g}", columns[k][i * widths[k] + c]);
      out << "\n";
    }
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  }
  const auto times = folder / "times.csv";
  const bool fresh = output_index == 0 || !std::filesystem::exists(times);
  std::ofstream out(times, fresh ? std::ios::trunc : std::ios::app);
  if (fresh) out << "output_index,time_s\n";
  out << fmt::format("{},{:.17g}\n", output_index, time);
}

}  // namespace meniscus
