// SPDX-License-Identifier: MIT
// Shell-front positions along the probe lines: where the solidus, the half-solid (f_s = 0.5) and the liquidus
// isotherms cross each line, as a time series (one row per output) in DIR/probes/<name>_fronts.csv:
//   time_s,solidus_m,half_solid_m,liquidus_m
// A front's position is its distance from the probe start: the first point where the temperature, sampled at
// the probe's points and interpolated linearly between them, rises to the isotherm of the material there.
// 0 means the line starts above the isotherm (no shell there yet); the probe's length, that the whole line is
// below it. Put the probe start on the cooled surface and its end in the liquid: the solidus front is then the
// shell thickness. The resolution is the probe's point spacing; linear interpolation is exact for a
// temperature linear between two points.
#pragma once
#include <array>
#include <filesystem>
#include <span>
#include <vector>

#include "meniscus/input/deck.hpp"
#include "meniscus/io/field_view.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

/// The three isotherms of a material, °C: solidus, f_s = 0.5 (from its liquid-fraction table), liquidus.
struct FrontIsotherms {
  double solidus = 0.0, half_solid = 0.0, liquidus = 0.0;
};
FrontIsotherms front_isotherms(const ThermalProperties& material);

/// Distance along the samples at which temperature − isotherm first turns ≥ 0 (see the header comment).
double front_position(std::span<const double> distance, std::span<const double> temperature,
                      std::span<const double> isotherm);

class ShellFronts {
 public:
  /// Each probe point takes the isotherms of the material of the cell that holds it.
  ShellFronts(const LineProbes& probes, const Mesh& mesh, const Deck& deck);

  /// Per probe: the solidus, half-solid and liquidus front positions (m) in the whole-mesh node temperature.
  std::vector<std::array<double, 3>> locate(const FieldView& temperature) const;
  /// Appends one row per probe to dir/probes/<name>_fronts.csv (a new file gets the header first).
  void write(const std::filesystem::path& dir, double time, const FieldView& temperature) const;

 private:
  const LineProbes* probes_;
  std::vector<std::array<std::vector<double>, 3>> isotherms_;  ///< per probe: solidus, half, liquidus per point
};

}  // namespace meniscus
