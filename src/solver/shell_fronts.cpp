// SPDX-License-Identifier: MIT
// Shell fronts along the probe lines (see shell_fronts.hpp).
#include "meniscus/solver/shell_fronts.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace meniscus {

FrontIsotherms front_isotherms(const ThermalProperties& m) {
  FrontIsotherms f{m.solidus, 0.5 * (m.solidus + m.liquidus), m.liquidus};
  if (m.liquid_fraction.empty()) return f;
  // f_l rises from 0 at the solidus to 1 at the liquidus: bisect f_l(T) = 0.5 between them.
  double lo = m.solidus, hi = m.liquidus;
  for (int k = 0; k < 100 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (m.liquid_fraction(mid) < 0.5 ? lo : hi) = mid;
  }
  f.half_solid = 0.5 * (lo + hi);
  return f;
}

double front_position(std::span<const double> d, std::span<const double> t, std::span<const double> iso) {
  if (d.empty()) return 0.0;
  double prev = t[0] - iso[0];
  if (prev >= 0.0) return 0.0;
  for (std::size_t i = 1; i < d.size(); ++i) {
    const double f = t[i] - iso[i];
    if (f >= 0.0) return d[i - 1] + (d[i] - d[i - 1]) * (-prev) / (f - prev);
    prev = f;
  }
  return d.back();
}

ShellFronts::ShellFronts(const LineProbes& probes, const Mesh& mesh, const Deck& deck) : probes_(&probes) {
  // Global cell → its block's material isotherms.
  std::vector<FrontIsotherms> of_block;
  for (const CellBlock& b : mesh.blocks) {
    FrontIsotherms f;
    for (const BlockConfig& bc : deck.blocks)
      if (bc.group == b.name)
        if (const MaterialConfig* m = deck.find_material(bc.material)) f = front_isotherms(m->thermal);
    of_block.push_back(f);
  }
  for (const Probe& p : probes.probes()) {
    std::array<std::vector<double>, 3> iso;
    for (const ProbePoint& pt : p.points) {
      std::size_t b = 0;
      while (b + 1 < mesh.blocks.size() && pt.cell >= mesh.blocks[b + 1].first_cell) ++b;
      iso[0].push_back(of_block[b].solidus);
      iso[1].push_back(of_block[b].half_solid);
      iso[2].push_back(of_block[b].liquidus);
    }
    isotherms_.push_back(std::move(iso));
  }
}

std::vector<std::array<double, 3>> ShellFronts::locate(const FieldView& temperature) const {
  std::vector<std::array<double, 3>> out;
  for (std::size_t p = 0; p < isotherms_.size(); ++p) {
    const std::vector<double> t = probes_->sample(static_cast<int>(p), temperature, false);
    std::vector<double> d;
    for (const ProbePoint& pt : probes_->probes()[p].points) d.push_back(pt.distance);
    std::array<double, 3> f{};
    for (int k = 0; k < 3; ++k) f[k] = front_position(d, t, isotherms_[p][k]);
    out.push_back(f);
  }
  return out;
}

void ShellFronts::write(const std::filesystem::path& dir, double time, const FieldView& temperature) const {
  const auto folder = dir / "probes";
  std::filesystem::create_directories(folder);
  const auto fronts = locate(temperature);
  for (std::size_t p = 0; p < fronts.size(); ++p) {
    const auto file = folder / fmt::format("{}_fronts.csv", probes_->probes()[p].name);
    const bool fresh = !std::filesystem::exists(file);
    std::ofstream out(file, std::ios::app);
    if (fresh) out << "time_s,solidus_m,half_solid_m,liquidus_m\n";
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", time, fronts[p][0], fronts[p][1], fronts[p][2]);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  }
}

}  // namespace meniscus
