// SPDX-License-Identifier: MIT
// The deck's [output] table: when results are written, which fields, and the line probes.
#pragma once
#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/core/source_ref.hpp"

namespace meniscus {

struct ProbeConfig {
  SourceRef where;
  std::string name;
  std::array<double, 3> start{}, end{};  ///< m
  int points = 2;
};

struct OutputConfig {
  double interval = 0.0;        ///< s; 0 = only the listed times and the end
  std::vector<double> times;    ///< s, hit exactly (the step is shortened to land on them)
  std::vector<std::string> fields{"temperature", "displacement", "stress", "equivalent_plastic_strain",
                                  "liquid_fraction"};
  std::vector<ProbeConfig> probes;

  bool wants(std::string_view field) const {
    return std::find(fields.begin(), fields.end(), field) != fields.end();
  }
};

}  // namespace meniscus
