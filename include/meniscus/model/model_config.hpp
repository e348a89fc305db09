// SPDX-License-Identifier: MIT
// The deck's description of the model the kernels work on: blocks of cells with their element choices and
// material, the initial state, thermal and mechanical boundary conditions. build_model() resolves these to
// node and DOF lists.
#pragma once
#include <array>
#include <string>

#include "meniscus/core/source_ref.hpp"
#include "meniscus/core/table.hpp"
#include "meniscus/element/element_options.hpp"
#include "meniscus/model/local_time.hpp"

namespace meniscus {

struct BlockConfig {
  SourceRef where;
  std::string group;     ///< mesh physical group (cells)
  std::string material;  ///< name of a [material.NAME] table
  Integration integration = Integration::reduced;
  PlaneMode plane = PlaneMode::generalized_plane_strain;  ///< 2D only
  double hourglass_stiffness = 0.05;  ///< Flanagan–Belytschko coefficient (reduced integration only)
  bool skip_liquid = true;            ///< no mechanics work in cells whose every node is above the liquidus
  bool plane_given = false;           ///< the deck set `plane` itself (refused on a 3D mesh)
};

struct InitialConditions {
  double temperature = 20.0;  ///< °C, uniform
};

enum class ThermalBcKind { temperature, flux, convection };
struct ThermalBc {
  SourceRef where;
  std::string group;  ///< facet set (flux, convection) or node set (temperature)
  ThermalBcKind kind = ThermalBcKind::temperature;
  Table1D value;      ///< temperature °C or flux W/m² (into the body), vs time s
  Table1D h;          ///< convection coefficient W/(m² K) vs surface temperature °C
  double ambient = 0.0;  ///< °C, convection sink temperature
};

enum class MechanicalBcKind { fixed, displacement, velocity, tie, pressure, symmetry };
struct MechanicalBc {
  SourceRef where;
  std::string group;                 ///< node set (fixed, displacement, velocity, tie, symmetry) or facet set (pressure)
  MechanicalBcKind kind = MechanicalBcKind::fixed;
  std::array<bool, 3> components{};  ///< x y z (a coordinate symmetry plane may also be `fixed` on its normal)
  Table1D value;                     ///< m (displacement), m/s (velocity), Pa (pressure, outward load) vs time s
  std::array<double, 3> normal{};    ///< symmetry: unit normal of the plane (any orientation)
  SourceRef normal_where;            ///< symmetry: where the normal is given
  LocalTime local_time;              ///< ferrostatic in 3D: p at each node's local time t − t_in (eq. 29)
};

}  // namespace meniscus
