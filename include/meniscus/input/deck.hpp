// SPDX-License-Identifier: MIT
// The input deck: what `parse_deck` produces and every solver object is built from. Each area owns the config
// type of its tables (mesh_config.hpp, material_config.hpp, model_config.hpp, contact_config.hpp,
// time_control.hpp, output_config.hpp, parallel_config.hpp); the Deck only gathers them.
//
// Units are SI throughout (m, s, kg, Pa, J, W) with temperatures in °C. Every struct that came from the deck
// keeps a SourceRef so that an error found later still names file, line and key. Nothing here allocates
// solver memory or touches the mesh.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "meniscus/contact/contact_config.hpp"
#include "meniscus/input/source_map.hpp"
#include "meniscus/io/output_config.hpp"
#include "meniscus/material/material_config.hpp"
#include "meniscus/mesh/mesh_config.hpp"
#include "meniscus/model/model_config.hpp"
#include "meniscus/parallel/parallel_config.hpp"
#include "meniscus/time/time_control.hpp"

namespace meniscus {

struct Deck {
  std::filesystem::path file;  ///< the deck itself
  MeshConfig mesh;
  std::vector<MaterialConfig> materials;
  std::vector<BlockConfig> blocks;
  InitialConditions initial;
  std::vector<ThermalBc> thermal_bcs;
  std::vector<MechanicalBc> mechanical_bcs;
  std::vector<ContactConfig> contacts;  ///< [[contact]]
  TimeControl time;
  OutputConfig output;
  ParallelConfig parallel;
  SourceMap sources;               ///< where each given key is (for checks made after parsing)
  std::vector<std::string> notes;     ///< what set-up changed that the user should hear of (dropped output times)
  std::vector<std::string> warnings;  ///< implausible values found at set-up, each "where: key: what" (sanity_checks.hpp)

  const MaterialConfig* find_material(const std::string& name) const {
    for (const auto& m : materials) if (m.name == name) return &m;
    return nullptr;
  }
};

}  // namespace meniscus
