// SPDX-License-Identifier: MIT
// Line probes: fields sampled at evenly spaced points of a segment, one CSV per probe and output time.
//
//   p_i = start + (end − start) · i / (points − 1),   i = 0 … points − 1
//   node field:  u(p_i) = Σ_a N_a(ξ_i) u_a   (bilinear / trilinear, exact for fields linear in x on affine cells)
//   cell field:  the value of the cell that holds p_i (the lowest-numbered one on a shared facet)
//
// Each point is located once, at construction: candidate cells from a uniform bucket grid over the cell
// bounding boxes, then ξ from Newton on x(ξ) = p (reference_cell.hpp), accepted when |ξ_i| ≤ 1 + 1e-9.
// 2D meshes take the probe's x and y; its z must be 0. Serial: call write() on one rank with whole-mesh fields.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meniscus/io/output_config.hpp"
#include "meniscus/io/field_view.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

struct ProbePoint {
  std::array<double, 3> x{};  ///< m
  double distance = 0.0;      ///< m, from the probe's start
  std::int32_t cell = 0;      ///< global cell index
  std::array<std::int32_t, 8> nodes{};  ///< the cell's nodes (nodes_per_cell used)
  std::array<double, 8> weights{};      ///< N_a(ξ) at the point
};

struct Probe {
  std::string name;
  std::vector<ProbePoint> points;
};

class LineProbes {
 public:
  /// Locates every point; a point outside the mesh (or a probe with < 1 point, or z ≠ 0 in 2D) is an InputError
  /// naming the probe, its deck location and the point.
  LineProbes(const Mesh& mesh, const std::vector<ProbeConfig>& probes);

  /// Writes dir/probes/<name>_<NNNNNN>.csv (NNNNNN = output_index; use the results step index) for every probe,
  /// columns distance_m,x,y,z then one per field component (component_names), and appends
  /// "output_index,time_s" to dir/probes/times.csv (started afresh at output_index 0).
  void write(const std::filesystem::path& dir, int output_index, double time, std::span<const FieldView> node_fields,
             std::span<const FieldView> cell_fields) const;

  /// Point values of one field on probe p: points × components, row-major.
  std::vector<double> sample(int p, const FieldView& field, bool on_cells) const;

  const std::vector<Probe>& probes() const { return probes_; }

 private:
  int nodes_per_cell_;
  std::vector<Probe> probes_;
};

}  // namespace meniscus
