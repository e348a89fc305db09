// SPDX-License-Identifier: MIT
// compare_results A.h5 B.h5 TOL [last|within]: every step of A must exist in B at the same time, with every dataset
// equal to within TOL relative to the dataset's largest magnitude (TOL = 0: bit for bit). TOL is a number, optionally
// followed by per-dataset values: "1e-12,stress=1e-6,gap=1e-8". With `last`, only the last
// step of each file is compared (a restarted run holds only the steps after its restart). With `within`, every step
// of B (none is fine) must be a step of A at the same time and agree with it (a killed or restarted run holds a
// part of the uninterrupted run's outputs). /mesh must agree bit for bit (every rank writes its slab of it). Exit 0
// when they agree.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "meniscus/io/h5_read.hpp"

int main(int argc, char** argv) {
  const std::string mode = argc == 5 ? argv[4] : "";
  if ((argc != 4 && argc != 5) || (argc == 5 && mode != "last" && mode != "within")) {
    std::fprintf(stderr, "usage: compare_results A.h5 B.h5 TOL [last|within]\n");
    return 2;
  }
  const bool last_only = mode == "last", within = mode == "within";
  const std::string a = argv[1], b = argv[2];
  double tol = 0.0;
  std::map<std::string, double> field_tol;
  {
    std::stringstream list(argv[3]);
    std::string item;
    for (bool first = true; std::getline(list, item, ','); first = false) {
      const auto eq = item.find('=');
      if (first && eq == std::string::npos) tol = std::atof(item.c_str());
      else if (eq != std::string::npos) field_tol[item.substr(0, eq)] = std::atof(item.c_str() + eq + 1);
      else return std::fprintf(stderr, "compare_results: bad tolerance item '%s'\n", item.c_str()), 2;
    }
  }
  try {
    auto steps_a = meniscus::list_group(a, "/steps"), steps_b = meniscus::list_group(b, "/steps");
    if (last_only && !steps_a.empty() && !steps_b.empty()) {
      steps_a = {steps_a.back()};
      steps_b = {steps_b.back()};
    }
    if (within) {  // A's steps at B's times, in B's order
      std::vector<std::string> matched;
      for (const std::string& sb : steps_b) {
        const double tb = meniscus::read_attribute(b, "/steps/" + sb, "time");
        const auto it = std::find_if(steps_a.begin(), steps_a.end(), [&](const std::string& sa) {
          return meniscus::read_attribute(a, "/steps/" + sa, "time") == tb;
        });
        if (it == steps_a.end()) {
          std::fprintf(stderr, "step %s of %s (t = %.17g s) is not a step of %s\n", sb.c_str(), b.c_str(), tb, a.c_str());
          return 1;
        }
        matched.push_back(*it);
      }
      steps_a = matched;
    } else if (steps_a.empty() || steps_a.size() != steps_b.size()) {
      std::fprintf(stderr, "%s has %zu steps, %s has %zu\n", a.c_str(), steps_a.size(), b.c_str(), steps_b.size());
      return 1;
    }
    for (const std::string& d : meniscus::list_group(a, "/mesh")) {
      const auto x = meniscus::read_dataset(a, "/mesh/" + d), y = meniscus::read_dataset(b, "/mesh/" + d);
      if (x.dims != y.dims || x.values != y.values) {
        std::fprintf(stderr, "/mesh/%s differs\n", d.c_str());
        return 1;
      }
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < steps_a.size(); ++k) {
      const std::string& s = steps_a[k];
      const std::string g = "/steps/" + s, gb = "/steps/" + steps_b[k];
      const double ta = meniscus::read_attribute(a, g, "time"), tb = meniscus::read_attribute(b, gb, "time");
      if (ta != tb) {
        std::fprintf(stderr, "step %s: time %.17g vs %.17g\n", s.c_str(), ta, tb);
        return 1;
      }
      for (const std::string& d : meniscus::list_group(a, g)) {
        const auto x = meniscus::read_dataset(a, g + "/" + d), y = meniscus::read_dataset(b, gb + "/" + d);
        if (x.dims != y.dims) {
          std::fprintf(stderr, "%s/%s: shapes differ\n", g.c_str(), d.c_str());
          return 1;
        }
        double scale = 0.0, diff = 0.0;
        for (std::size_t i = 0; i < x.values.size(); ++i) {
          scale = std::max(scale, std::abs(x.values[i]));
          diff = std::max(diff, std::abs(x.values[i] - y.values[i]));
        }
        const double rel = scale > 0.0 ? diff / scale : diff;
        worst = std::max(worst, rel);
        const auto ft = field_tol.find(d);
        const double limit = ft == field_tol.end() ? tol : ft->second;
        if (rel > limit) {
          std::fprintf(stderr, "%s/%s: max difference %.3e relative (tolerance %.1e)\n", g.c_str(), d.c_str(), rel, limit);
          return 1;
        }
        // Tolerance 0 means the same bits (NaN included, which the difference above would not see).
        std::size_t differing = 0;
        if (limit == 0.0)
          for (std::size_t i = 0; i < x.values.size(); ++i)
            differing += std::memcmp(&x.values[i], &y.values[i], sizeof(double)) != 0;
        if (differing > 0) {
          std::fprintf(stderr, "%s/%s: %zu of %zu values differ in their bits\n", g.c_str(), d.c_str(), differing,
                       x.values.size());
          return 1;
        }
      }
    }
    std::printf("compare_results: %zu steps agree, worst relative difference %.3e\n", steps_a.size(), worst);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_results: %s\n", e.what());
    return 1;
  }
}
