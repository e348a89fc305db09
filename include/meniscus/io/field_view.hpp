// SPDX-License-Identifier: MIT
// A named, read-only view of one output field: rows (nodes or cells) × components, row-major.
//
// Names are the dataset names in results.h5 and the column stems in probe CSVs: "temperature" (°C),
// "displacement" (m, 3 components), "stress" (Pa, Voigt xx yy zz yz xz xy), "equivalent_plastic_strain",
// "liquid_fraction"; any other name is written the same way.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace meniscus {

struct FieldView {
  std::string_view name;
  int components = 1;
  std::span<const double> values;  ///< rows × components
  std::size_t rows() const { return components > 0 ? values.size() / static_cast<std::size_t>(components) : 0; }
};

/// Column / array names of a field's components: 1 → "name"; 3 → name_x, _y, _z; 6 → Voigt name_xx, _yy, _zz,
/// _yz, _xz, _xy; otherwise name_0 … name_{n−1}.
inline std::vector<std::string> component_names(std::string_view name, int components) {
  const std::string base(name);
  if (components == 1) return {base};
  static constexpr const char* vec[] = {"x", "y", "z"};
  static constexpr const char* voigt[] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  std::vector<std::string> out;
  for (int c = 0; c < components; ++c) {
    const std::string suffix = components == 3 ? vec[c] : components == 6 ? voigt[c] : std::to_string(c);
    out.push_back(base + "_" + suffix);
  }
  return out;
}

}  // namespace meniscus
