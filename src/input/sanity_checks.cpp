// SPDX-License-Identifier: MIT
// Physical sanity checks of a deck and its mesh extent (see sanity_checks.hpp for what is refused and warned).
#include "meniscus/input/sanity_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "meniscus/core/error.hpp"
#include "meniscus/material/steel_solidification.hpp"

namespace meniscus {
namespace {

/// Largest value a time table takes within [0, end] (linear between points, held outside).
double max_within(const Table1D& t, double end) {
  double v = std::max(t(0.0), t(end));
  for (std::size_t i = 0; i < t.x().size(); ++i)
    if (t.x()[i] > 0.0 && t.x()[i] < end) v = std::max(v, t.y()[i]);
  return v;
}

/// A target step above a tenth of the run: the scaled mass grows as Δt², so inertia swamps the quasi-static
/// response (a 10 s target over a 0.5 s run gave an added-mass ratio of 1e16 and stresses far above yield).
void refuse_oversized_target_step(const Deck& deck) {
  const TimeControl& t = deck.time;
  if (!t.mass_scaling()) return;
  const double largest = max_within(t.target_dt, t.end_time);
  if (largest <= 0.1 * t.end_time) return;
  throw InputError(fmt::format(
      "{}: a target step of {} s is more than a tenth of the run (time.end = {} s): mass scaling to it would "
      "add so much mass that inertia, not the material, sets the stresses; use a target below {} s (solidifying "
      "shells typically run at 1e-5 to 1e-3 s)",
      deck.sources.at("time.target_dt").str(), largest, t.end_time, 0.1 * t.end_time));
}

struct NamedTemperature {
  std::string key;
  double value;
};

/// Every temperature the deck prescribes (initial, boundary, mold), with its key.
std::vector<NamedTemperature> prescribed_temperatures(const Deck& d) {
  std::vector<NamedTemperature> out{{"initial.temperature", d.initial.temperature}};
  for (std::size_t i = 0; i < d.thermal_bcs.size(); ++i) {
    const ThermalBc& bc = d.thermal_bcs[i];
    if (bc.kind == ThermalBcKind::temperature) out.push_back({fmt::format("thermal_bc[{}].value", i), bc.value.max_value()});
    if (bc.kind == ThermalBcKind::convection) out.push_back({fmt::format("thermal_bc[{}].ambient", i), bc.ambient});
  }
  for (std::size_t i = 0; i < d.contacts.size(); ++i)
    if (d.contacts[i].heat != ContactHeat::flux)
      out.push_back({fmt::format("contact[{}].mold_temperature", i), d.contacts[i].mold_temperature.max_value()});
  return out;
}

void warn_implausible_temperatures(const Deck& d, std::vector<std::string>& warnings) {
  double top_liquidus = -1e300;
  for (const MaterialConfig& m : d.materials) {
    top_liquidus = std::max(top_liquidus, m.thermal.liquidus);
    for (const char* which : {"solidus", "liquidus"}) {
      const double t = std::string_view(which) == "solidus" ? m.thermal.solidus : m.thermal.liquidus;
      if (t > hottest_plausible_liquidus)
        warnings.push_back(fmt::format(
            "{}: {} {} °C is above the liquidus of any steel (pure iron melts at 1538 °C): is this deck in Kelvin? "
            "Meniscus reads every temperature in °C (subtract 273.15)",
            d.sources.at(fmt::format("material.{}.{}", m.name, which)).str(), which, t));
    }
  }
  for (const NamedTemperature& t : prescribed_temperatures(d))
    if (t.value > top_liquidus + largest_plausible_superheat)
      warnings.push_back(fmt::format(
          "{}: {} °C is {} °C above the highest liquidus ({} °C); casting superheats are tens of °C: is this deck "
          "in Kelvin, or the value mistyped?",
          d.sources.at(t.key).str(), t.value, t.value - top_liquidus, top_liquidus));
}

/// A steel whose solidus and liquidus came from the deck or the paper's grade while its carbon says otherwise:
/// the phase fractions, the δ-ferrite switch and the creep laws follow the carbon, the latent heat the two
/// temperatures.
void warn_carbon_mismatch(const Deck& d, std::vector<std::string>& warnings) {
  for (const MaterialConfig& m : d.materials) {
    if (m.model != MaterialModel::steel) continue;
    const SteelConfig& s = m.steel;
    const double liq = won_thomas_liquidus({s.carbon, s.manganese, s.silicon, s.phosphorus, s.sulfur});
    if (std::abs(liq - m.thermal.liquidus) <= liquidus_tolerance) continue;
    const std::string key = fmt::format("material.{}.", m.name);
    const bool carbon_given = d.sources.has(key + "carbon");
    warnings.push_back(fmt::format(
        "{}: {} %C gives a liquidus of {:.1f} °C (Won & Thomas 2001), {:.1f} °C {} the material's {} °C: the "
        "solidus and liquidus belong to another carbon content; give both for this steel, or leave both out to "
        "compute them from the composition",
        d.sources.at(key + (carbon_given ? "carbon" : d.sources.has(key + "liquidus") ? "liquidus" : "grade")).str(),
        s.carbon, liq, std::abs(liq - m.thermal.liquidus), liq < m.thermal.liquidus ? "below" : "above",
        m.thermal.liquidus));
  }
}

}  // namespace

std::vector<std::string> check_deck_sanity(const Deck& deck) {
  refuse_oversized_target_step(deck);
  std::vector<std::string> warnings;
  warn_implausible_temperatures(deck, warnings);
  warn_carbon_mismatch(deck, warnings);
  return warnings;
}

std::vector<std::string> check_mesh_sanity(const Deck& deck, const Mesh& mesh) {
  std::vector<std::string> warnings;
  if (mesh.num_nodes() == 0) return warnings;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < mesh.num_nodes(); ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], mesh.coordinates[static_cast<std::size_t>(i) * 3 + d]);
      hi[d] = std::max(hi[d], mesh.coordinates[static_cast<std::size_t>(i) * 3 + d]);
    }
  double extent = 0.0;
  for (int d = 0; d < 3; ++d) extent = std::max(extent, hi[d] - lo[d]);
  const std::string where = deck.sources.at(deck.sources.has("mesh.scale") ? "mesh.scale" : "mesh.file").str();
  if (extent > largest_plausible_extent)
    warnings.push_back(fmt::format(
        "{}: the mesh is {:.4g} m across (after mesh.scale = {}): larger than any strand section; drawn in mm? "
        "set mesh.scale = 1e-3",
        where, extent, deck.mesh.scale));
  else if (extent < smallest_plausible_extent)
    warnings.push_back(fmt::format(
        "{}: the mesh is {:.4g} m across (after mesh.scale = {}): smaller than a millimetre; is mesh.scale applied "
        "to a mesh already in metres?",
        where, extent, deck.mesh.scale));
  return warnings;
}

}  // namespace meniscus
