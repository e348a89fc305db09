// SPDX-License-Identifier: MIT
// The input deck as plain structs: what `parse_deck` produces and every solver object is built from.
//
// Units are SI throughout (m, s, kg, Pa, J, W) with temperatures in °C. Every struct that came from the deck
// keeps a SourceRef so that an error found later (a missing mesh group, say) still names file, line and key.
// Nothing here allocates solver memory or touches the mesh.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "meniscus/contact/local_time.hpp"
#include "meniscus/contact/mold_profile.hpp"
#include "meniscus/core/table.hpp"

namespace meniscus {

/// Where a value came from: "cases/x.toml:12:3: block[1].group".
struct SourceRef {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< dotted key path, arrays as name[i] (0-based)
  std::string str() const {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key;
  }
};

// ---------------------------------------------------------------- mesh
struct MeshConfig {
  SourceRef where;
  std::filesystem::path file;  ///< .msh (format 4) or .geo; relative paths are relative to the deck's folder
  double scale = 1.0;          ///< coordinates are multiplied by this (e.g. 1e-3 for a mesh in mm)
  std::vector<std::pair<std::string, double>> parameters;  ///< .geo DefineNumber overrides, by name
};

// ---------------------------------------------------------------- materials
enum class MaterialModel { elastic_plastic, steel };

/// Heat conduction with an enthalpy method. density is constant (mass is conserved in the Lagrangian frame).
struct ThermalProperties {
  double density = 0.0;      ///< kg/m³
  Table1D conductivity;      ///< W/(m K) vs °C
  Table1D enthalpy;          ///< J/kg vs °C, strictly increasing, latent heat included
  Table1D liquid_fraction;   ///< 0..1 vs °C (default: linear between solidus and liquidus)
  double solidus = 0.0;      ///< °C
  double liquidus = 0.0;     ///< °C
  double latent_heat = 0.0;  ///< J/kg, released between solidus and liquidus (used for eq. 19)
};

struct ElasticProperties {
  Table1D youngs_modulus;  ///< Pa vs °C
  Table1D poisson_ratio;   ///< − vs °C
  Table1D thermal_strain;  ///< linear thermal strain ε_th vs °C (0 at the reference temperature, eq. 27)
};

/// Plain-carbon steel (issue 4): constitutive laws and generated property tables.
struct SteelConfig {
  double carbon = 0.27;                  ///< wt% C
  double liquid_yield_stress = 0.01e6;   ///< Pa, the near-zero-strength J2 model above the solidus
  double ferrite_switch = 0.10;          ///< δ law when (δ+α) > this fraction of the solid
  Table1D ferrite_fraction;              ///< optional user curve: (δ+α) share of the solid vs °C
  double reference_temperature = -1e30;  ///< TLE reference; < -1e29 means "the solidus"
};

struct MaterialConfig {
  SourceRef where;
  std::string name;
  MaterialModel model = MaterialModel::elastic_plastic;
  ThermalProperties thermal;
  ElasticProperties elastic;
  Table1D yield_stress;  ///< elastic_plastic: Pa vs °C
  SteelConfig steel;     ///< steel only
};

// ---------------------------------------------------------------- blocks
enum class Integration { full, reduced };
enum class PlaneMode { plane_strain, generalized_plane_strain };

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

// ---------------------------------------------------------------- initial and boundary conditions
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

// ---------------------------------------------------------------- mold contact
/// A rigid mold wall against the strand's outer surface: node-to-surface penalty contact with Coulomb friction and
/// the gap-dependent heat transfer of paper eq. 28. The mold is either a polyline in the x-y plane moved by
/// taper and translation tables (`mold`), or a cross-section that changes with depth below the mold top
/// (`profile`: funnel, rectangle or profiles at a few depths, contact/mold_profile.hpp). In 3D the section is
/// extruded along z, each node at its own depth when `local_time` is on.
struct ContactConfig {
  SourceRef where;
  std::string group;  ///< facet set of the strand surface that may touch the mold
  std::vector<std::array<double, 3>> mold;  ///< polyline vertices at t = 0, m (z ignored); empty with `profile`
  MoldProfile profile;                      ///< a depth-dependent section (monostate: the polyline `mold`)
  SourceRef profile_where;                  ///< where the section is given
  double meniscus_level = 0.0;  ///< Z_m, m below the mold top: the slice (the 3D leading edge) is there at t = 0
  LocalTime local_time;         ///< 3D: each node at Z_m + V_c (t − t_in(z)) (eq. 29)
  Table1D velocity_x{0.0}, velocity_y{0.0};  ///< rigid translation velocity of the mold, m/s vs time s
  double taper = 0.0;          ///< 1/m: fraction of the mold width lost per metre below the meniscus
  double casting_speed = 0.0;  ///< m/s: distance below the meniscus is casting_speed · t
  std::array<double, 3> taper_center{};  ///< m: the taper shrinks the mold towards this point
  double friction = 0.1;       ///< Coulomb coefficient μ
  double penalty_scale = 1.0;  ///< k_pen = scale · (λ+2μ) ∫N dA / h of the adjacent cell
  Table1D mold_temperature{150.0};  ///< hot-face temperature, °C vs time s
  double critical_gap = 1.0e-4;     ///< d0, m: h = h(d0) for gaps below it
  Table1D gas_conductivity;         ///< W/(m K) vs mean gap temperature °C (default: air, Incropera)
  double contact_resistance = 0.0;  ///< R_c, m² K/W (with h0 it follows from continuity at d0)
  double contact_conductance = 0.0; ///< h0, W/(m² K) for gaps ≤ d0; 0: eq. 28 at d0
  double strand_emissivity = 0.8, mold_emissivity = 0.5;
};

// ---------------------------------------------------------------- time control
struct TimeControl {
  double end_time = 0.0;             ///< s
  /// s vs simulated time s: > 0 switches variable mass scaling on to reach this step. A schedule lets the step
  /// grow once a shell carries the strain energy (all its values > 0).
  Table1D target_dt{0.0};
  bool mass_scaling() const { return target_dt.y().front() > 0.0; }
  double fixed_dt = 0.0;             ///< s; > 0 forces this step (no mass scaling); refused above a stability limit
  int mass_scaling_interval = 100;   ///< steps between recomputations of the scaled masses
  double safety_factor = 0.9;        ///< applied to every stability limit
  bool thermal_subcycling = true;    ///< thermal sub-steps inside one mechanical step when its limit is lower
  double bulk_viscosity = 0.06;      ///< linear bulk viscosity coefficient (damps volumetric ringing)
  double energy_ratio_warning = 0.05;  ///< warn when kinetic/strain energy exceeds this (the paper's 5 %)
  /// The strand's quasi-static motion is the one its molds carry it with (reference_motion = "mold"): it starts
  /// with that velocity, mass scaling adds mass moving with it, and the audit's KE is that of v − v_mold.
  bool mold_reference_motion = false;
  double checkpoint_every = 0.0;     ///< s of simulated time; 0 = only on SIGINT/failure
  double progress_interval = 1.0;    ///< s of wall time between progress lines
};

// ---------------------------------------------------------------- output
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
};

/// Domain decomposition under mpirun ([parallel]).
struct ParallelConfig {
  double solid_cell_weight = 2.0;   ///< partition weight of a cell holding solid or mushy material (liquid: 1)
  double rebalance_interval = 0.0;  ///< s of simulated time between repartitions from the state; 0 = never
};

// ---------------------------------------------------------------- the whole deck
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

  const MaterialConfig* find_material(const std::string& name) const {
    for (const auto& m : materials) if (m.name == name) return &m;
    return nullptr;
  }
};

}  // namespace meniscus
