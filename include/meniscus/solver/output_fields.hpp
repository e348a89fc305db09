// SPDX-License-Identifier: MIT
// The fields of a results frame: what [output].fields asks for, computed from the model and the contacts,
// moved to each rank's block of rows for its slab of results.h5 (and gathered whole on rank 0 for the probes).
#pragma once
#include <vector>

#include "meniscus/io/field_view.hpp"
#include "meniscus/io/output_config.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

class Simulation;

/// Cell fields of a model in its cell order: stress (6 per cell), mean nodal temperature, liquid fraction of it.
std::vector<double> cell_stress(const Model& model);
std::vector<double> cell_temperature(const Model& model);
std::vector<double> cell_liquid_fraction(const Model& model);

/// The fields of one output, owned here so that the views stay valid while written.
struct OutputFields {
  struct Field {
    const char* name;
    int components;
    bool on_cells;
    std::vector<double> block, whole;  ///< this rank's block; the whole field on rank 0 (probes only)
  };
  std::vector<Field> fields;
  std::vector<FieldView> nodes, cells, probe_nodes, probe_cells;

  /// Collective. `for_probes`: also gather every field whole on rank 0.
  void collect(const Simulation& sim, const OutputConfig& out, bool for_probes);
};

}  // namespace meniscus
