// SPDX-License-Identifier: MIT
#include "meniscus/contact/gap_conductance.hpp"

#include <algorithm>

namespace meniscus {

Table1D air_conductivity_table() {
  // Incropera & DeWitt, Table A.4 (air at 1 atm): k in mW/(m K) at 300 ... 1500 K.
  const double kelvin[] = {300, 400, 600, 800, 1000, 1200, 1400, 1500};
  const double milli[] = {26.3, 33.8, 46.9, 57.3, 66.7, 76.3, 91.0, 100.0};
  std::vector<double> t, k;
  for (int i = 0; i < 8; ++i) {
    t.push_back(kelvin[i] - 273.15);
    k.push_back(milli[i] * 1e-3);
  }
  return Table1D(std::move(t), std::move(k));
}

double radiation_coefficient(double ts, double tm, double es, double em) {
  constexpr double sigma = 5.670374e-8;  // W/(m² K⁴)
  const double a = ts + 273.15, b = tm + 273.15;
  return sigma * (a * a + b * b) * (a + b) / (1.0 / es + 1.0 / em - 1.0);
}

double GapConductance::operator()(double gap, double ts, double tm) const {
  const double d = std::max(gap, critical_gap);
  const double k = gas_conductivity(0.5 * (ts + tm));
  return 1.0 / (d / k + contact_resistance) + radiation_coefficient(ts, tm, strand_emissivity, mold_emissivity);
}

double GapConductance::strand_slope(double gap, double ts, double tm) const {
  constexpr double sigma = 5.670374e-8;
  const double d = std::max(gap, critical_gap);
  const double mean = 0.5 * (ts + tm);
  const double k = gas_conductivity(mean), dk = 0.5 * gas_conductivity.slope(mean);
  const double r = d / k + contact_resistance;
  const double a = ts + 273.15, b = tm + 273.15;
  const double e = 1.0 / strand_emissivity + 1.0 / mold_emissivity - 1.0;
  return d * dk / (k * k * r * r) + sigma * (2.0 * a * (a + b) + a * a + b * b) / e;
}

}  // namespace meniscus
