// SPDX-License-Identifier: MIT
// Test helper for the CLI tests: reads the /steps of results.h5 (layout in include/meniscus/io/results_writer.hpp)
// so that the shell tests need neither Python nor the HDF5 tools.
//
//   h5_steps times FILE        one line per step: "<group> <time, %.17g>"
//   h5_steps last FILE         the last step as "<group> <time>"; fails if there is none, or if any of its
//                              datasets is empty or holds a non-finite value (a readable, good state)
//   h5_steps same-last A B     the last steps of A and B are bit-identical: time, dataset names, shapes and
//                              every value compared as bytes (so −0 ≠ +0, and NaN is equal only to itself)
//   h5_steps same-at A B T     the same for the steps of A and B whose time is T (to 1e-12 relative); the
//                              step numbers may differ (a restarted run numbers its own outputs)
// Exit status: 0 yes, 1 no (the reason on stderr), 2 usage or unreadable file.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "meniscus/io/h5_read.hpp"

namespace {

using meniscus::H5Array;

struct Step {
  std::string group;  ///< "/steps/000003"
  double time = 0.0;  ///< s
};

std::vector<Step> steps_of(const std::string& file) {
  std::vector<Step> out;
  for (const std::string& name : meniscus::list_group(file, "/steps")) {
    const std::string group = "/steps/" + name;
    out.push_back({group, meniscus::read_attribute(file, group, "time")});
  }
  return out;
}

bool last_step(const std::string& file, Step& step) {
  const auto steps = steps_of(file);
  if (steps.empty()) {
    std::fprintf(stderr, "%s: no steps\n", file.c_str());
    return false;
  }
  step = steps.back();
  return true;
}

int print_times(const std::string& file) {
  for (const Step& s : steps_of(file)) std::printf("%s %.17g\n", s.group.c_str(), s.time);
  return 0;
}

int check_last(const std::string& file) {
  Step s;
  if (!last_step(file, s)) return 1;
  const auto names = meniscus::list_group(file, s.group);
  if (names.empty()) {
    std::fprintf(stderr, "%s: %s holds no fields\n", file.c_str(), s.group.c_str());
    return 1;
  }
  for (const std::string& name : names) {
    const H5Array a = meniscus::read_dataset(file, s.group + "/" + name);
    if (a.values.empty()) {
      std::fprintf(stderr, "%s: %s/%s is empty\n", file.c_str(), s.group.c_str(), name.c_str());
      return 1;
    }
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!std::isfinite(a.values[i])) {
        std::fprintf(stderr, "%s: %s/%s[%zu] = %g\n", file.c_str(), s.group.c_str(), name.c_str(), i, a.values[i]);
        return 1;
      }
  }
  std::printf("%s %.17g\n", s.group.c_str(), s.time);
  return 0;
}

bool step_at(const std::string& file, double t, Step& step) {
  for (const Step& s : steps_of(file))
    if (std::abs(s.time - t) <= 1e-12 * std::abs(t)) {
      step = s;
      return true;
    }
  std::fprintf(stderr, "%s: no step at t = %.17g s\n", file.c_str(), t);
  return false;
}

int same_steps(const std::string& fa, const Step& a, const std::string& fb, const Step& b) {
  if (std::memcmp(&a.time, &b.time, sizeof(double)) != 0) {
    std::fprintf(stderr, "last step times differ: %.17g (%s) vs %.17g (%s)\n", a.time, fa.c_str(), b.time,
                 fb.c_str());
    return 1;
  }
  const auto names = meniscus::list_group(fa, a.group);
  if (names != meniscus::list_group(fb, b.group)) {
    std::fprintf(stderr, "the last steps hold different fields\n");
    return 1;
  }
  int differing = 0;
  for (const std::string& name : names) {
    const H5Array x = meniscus::read_dataset(fa, a.group + "/" + name);
    const H5Array y = meniscus::read_dataset(fb, b.group + "/" + name);
    if (x.dims != y.dims) {
      std::fprintf(stderr, "%s: shapes differ\n", name.c_str());
      ++differing;
      continue;
    }
    std::size_t n = 0, first = 0;
    for (std::size_t i = 0; i < x.values.size(); ++i)
      if (std::memcmp(&x.values[i], &y.values[i], sizeof(double)) != 0 && n++ == 0) first = i;
    if (n > 0) {
      std::fprintf(stderr, "%s: %zu of %zu values differ, first [%zu]: %.17g vs %.17g\n", name.c_str(), n,
                   x.values.size(), first, x.values[first], y.values[first]);
      ++differing;
    }
  }
  if (differing == 0)
    std::printf("%s %s and %s %s (t = %.17g s, %zu fields) are bit-identical\n", fa.c_str(), a.group.c_str(),
                fb.c_str(), b.group.c_str(), a.time, names.size());
  return differing == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  try {
    if (cmd == "times" && argc == 3) return print_times(argv[2]);
    if (cmd == "last" && argc == 3) return check_last(argv[2]);
    if (cmd == "same-last" && argc == 4) {
      Step a, b;
      if (!last_step(argv[2], a) || !last_step(argv[3], b)) return 1;
      return same_steps(argv[2], a, argv[3], b);
    }
    if (cmd == "same-at" && argc == 5) {
      Step a, b;
      const double t = std::stod(argv[4]);
      if (!step_at(argv[2], t, a) || !step_at(argv[3], t, b)) return 1;
      return same_steps(argv[2], a, argv[3], b);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "h5_steps: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: h5_steps times FILE | last FILE | same-last A B | same-at A B T\n");
  return 2;
}
