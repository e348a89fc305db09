// SPDX-License-Identifier: MIT
// J2 elastic–perfectly-plastic material: parameters and the stress-free state (the update is inline in the header).
#include "meniscus/material/elastic_plastic.hpp"

#include <algorithm>
#include <string>

#include "meniscus/core/error.hpp"

namespace meniscus {

ElasticPlastic::Params ElasticPlastic::make_params(const MaterialConfig& m) {
  const std::string who = (m.where.file.empty() ? std::string() : m.where.str() + ": ") + "material '" + m.name + "'";
  if (m.elastic.youngs_modulus.empty()) throw InputError(who + ": elastic_plastic needs youngs_modulus");
  if (m.yield_stress.empty()) throw InputError(who + ": elastic_plastic needs yield_stress");
  if (!(m.elastic.youngs_modulus.min_value() > 0.0)) throw InputError(who + ": youngs_modulus must be > 0");
  if (m.yield_stress.min_value() < 0.0) throw InputError(who + ": yield_stress must be ≥ 0");
  Params p;
  p.youngs_modulus = m.elastic.youngs_modulus;
  p.poisson_ratio = m.elastic.poisson_ratio.empty() ? Table1D(0.3) : m.elastic.poisson_ratio;
  if (!(p.poisson_ratio.min_value() > -1.0) || !(p.poisson_ratio.max_value() < 0.5))
    throw InputError(who + ": poisson_ratio must lie in (−1, 0.5)");
  p.thermal_strain = m.elastic.thermal_strain.empty() ? Table1D(0.0) : m.elastic.thermal_strain;
  p.yield_stress = m.yield_stress;
  return p;
}

void ElasticPlastic::make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s) {
  const double eth = p.thermal_strain(temperature);
  s.plastic_strain = strain;
  for (int i = 0; i < 3; ++i) s.plastic_strain[i] -= eth;
}

}  // namespace meniscus
