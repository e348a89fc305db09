// SPDX-License-Identifier: MIT
// Everything a time integrator works on: nodal fields, blocks of cells with their precomputed geometry and
// material-point history, boundary conditions resolved to node/DOF lists. Built once by build_model()
// (solver/build_model.hpp) from a validated Deck and a Mesh; nothing in it is resized during the time loop.
// The kernels (thermal/, mechanics/, contact/) read and write it; the integrators (solver/) own it.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "meniscus/model/local_time.hpp"
#include "meniscus/core/corner_sum.hpp"
#include "meniscus/core/table.hpp"
#include "meniscus/element/element_geometry.hpp"
#include "meniscus/element/element_options.hpp"
#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/material_point.hpp"
#include "meniscus/material/steel.hpp"
#include "meniscus/model/cell_subset.hpp"
#include "meniscus/model/model_config.hpp"

namespace meniscus {

/// Heat-conduction data of one material (enthalpy method).
struct ThermalMaterial {
  std::string name;
  double density = 0.0;      ///< kg/m³
  double solidus = 0.0;      ///< °C
  double liquidus = 0.0;     ///< °C
  double latent_slope = 0.0; ///< L/(T_liq − T_sol), J/(kg K): removed from dH/dT for the stable step (eq. 19)
  Table1D conductivity;      ///< W/(m K) vs °C
  Table1D enthalpy;          ///< J/kg vs °C
  Table1D temperature_of_enthalpy;  ///< °C vs J/kg (inverse of `enthalpy`)
  Table1D liquid_fraction;   ///< vs °C

  /// Sensible specific heat (eq. 19): dH/dT without the latent part, J/(kg K).
  double sensible_heat(double T) const {
    const double c = enthalpy.slope(T);
    return (T > solidus && T < liquidus) ? c - latent_slope : c;
  }
};

/// Material-point history of one block for model M, double-buffered (old → new, swapped once per step).
template <MaterialLaw M>
struct MaterialPoints {
  using model_type = M;
  typename M::Params params;
  std::vector<typename M::State> old_state, new_state;  ///< [cell * points + q] (ElementGeometry::point)
};
using BlockMaterial = std::variant<MaterialPoints<ElasticPlastic>, MaterialPoints<Steel>>;

struct Block {
  std::string name;
  Integration integration = Integration::reduced;
  PlaneMode plane = PlaneMode::generalized_plane_strain;
  double hourglass_stiffness = 0.05;
  bool skip_liquid = true;
  int first_cell = 0;  ///< global index of the first cell (output order)
  std::vector<std::int32_t> cells_to_nodes;
  std::vector<std::int64_t> source_ids;  ///< gmsh tags for messages
  ElementGeometry geometry;
  int thermal_material = 0;  ///< index into Model::thermal_materials
  double density = 0.0;      ///< physical, kg/m³
  BlockMaterial material;

  // Per-cell results of the last mechanical update.
  std::vector<double> stress;          ///< cell-average Cauchy stress, Pa [cell*6]
  std::vector<double> lame_lambda;     ///< tangent λ, Pa
  std::vector<double> lame_mu;         ///< tangent μ, Pa
  std::vector<double> scaled_density;  ///< mechanical density after mass scaling, kg/m³
  std::vector<std::uint8_t> liquid;    ///< 1 when the cell was skipped as fully liquid

  // The cells split for overlapping the exchange of shared nodes (set once after the domain decomposition; in cell order,
  // together covering every cell once). On a rank without neighbours every cell is interior.
  std::vector<CellRange> boundary_cells;  ///< runs of cells touching a shared node
  std::vector<CellRange> interior_cells;  ///< runs of the other cells

  int num_cells() const { return geometry.cells; }
  /// The nodes of local cell c (geometry.nodes of them).
  const std::int32_t* nodes_of(int c) const { return cells_to_nodes.data() + static_cast<std::size_t>(c) * geometry.nodes; }
  double* stress_of(int c) { return stress.data() + static_cast<std::size_t>(c) * 6; }
  const double* stress_of(int c) const { return stress.data() + static_cast<std::size_t>(c) * 6; }
};

struct FixedTemperature {
  std::vector<std::int32_t> nodes;
  Table1D value;  ///< °C vs s
};

/// Flux or convection on a facet set, lumped to the facet nodes.
struct SurfaceHeat {
  ThermalBcKind kind = ThermalBcKind::flux;
  std::vector<std::int32_t> entry_corner;  ///< per facet node: its corner slot in the facet's cell
  std::vector<double> entry_area;          ///< ∫ N_a dA of each facet node, m² (m per unit thickness in 2D)
  std::vector<std::int32_t> nodes;  ///< the facet nodes this rank owns, increasing (lump_boundary_terms)
  std::vector<double> area;         ///< their whole ∫ N_a dA over every facet of the set
  Table1D value;                    ///< flux W/m² vs s
  Table1D h;                        ///< W/(m² K) vs °C
  double ambient = 0.0;
};

struct KinematicBc {
  MechanicalBcKind kind = MechanicalBcKind::fixed;
  std::vector<std::int32_t> dofs;  ///< node*3 + component
  Table1D value;
};

/// Equal-displacement tie: every node of the set moves with one value of `component`. A tie that contains a node
/// under a kinematic boundary condition of that component follows the condition instead (decided on the whole
/// mesh, so that every rank agrees).
struct Tie {
  std::vector<std::int32_t> nodes;
  int component = 0;
  bool constrained = false;  ///< follows `kind` with `value` (fixed, velocity or displacement)
  MechanicalBcKind kind = MechanicalBcKind::fixed;
  Table1D value;
};

/// A node on one or more mirror planes of any orientation: its velocity (hence displacement) has no component
/// along the directions q[0..count), the planes' normals made orthonormal and orthogonal to the node's
/// constrained coordinate axes (which are zero already), so that every constraint on the node holds at once.
struct SkewConstraint {
  std::int32_t node = 0;
  int count = 0;
  std::array<std::array<double, 3>, 3> q{};
};

struct PressureLoad {
  std::vector<std::int32_t> entry_corner;  ///< per facet node: its corner slot in the facet's cell
  std::vector<double> entry_area_normal;   ///< ∫ N_a n dA of each facet node (3 each), outward
  std::vector<std::int32_t> nodes;  ///< the facet nodes this rank owns, increasing (lump_boundary_terms)
  std::vector<double> area_normal;  ///< their whole ∫ N_a n dA (3 each)
  Table1D value;                    ///< Pa vs s; traction = −p n
  LocalTime local_time;             ///< 3D ferrostatic: node a is loaded with value(t − t_in(z_a)) (eq. 29)
};

/// The out-of-plane strain of generalized plane strain: one global DOF advanced like any other.
struct OutOfPlane {
  bool active = false;
  double strain = 0.0, rate = 0.0, acceleration = 0.0;
  double mass = 0.0;       ///< generalized mass, kg (so that ω Δt stays well below 2)
  double stiffness = 0.0;  ///< Σ (λ+2μ) A, N/m-equivalent
  double force = 0.0;      ///< −Σ σ_zz A (net out-of-plane force; zero at equilibrium)
};

struct Model {
  int dim = 2;
  int num_nodes = 0;
  int num_cells = 0;
  std::vector<double> x;  ///< reference coordinates [node*3 + d], m

  // Mechanics (always 3 components per node; z unused in 2D).
  std::vector<double> u, v, a, f;  ///< m, m/s (at n−½ / n+½), m/s², N
  std::vector<double> mass;        ///< scaled lumped mass per node, kg
  std::vector<double> inverse_mass;  ///< 1/mass, refreshed whenever mass changes
  std::vector<double> mass_physical;
  std::vector<double> mass_previous;  ///< scratch of the mass-scaling pass (momentum conservation)
  std::vector<std::uint8_t> dof_constrained;  ///< per dof: 1 when a kinematic BC controls it
  std::vector<std::uint8_t> node_owned;  ///< 1 where this rank counts the node in global sums (all in serial)
  // time.reference_motion = "mold" (empty otherwise): the velocity the molds carry each node with, m/s [node*3 + d]
  // (mass scaling adds mass moving with it); for the energy audit the mean velocity over the previous
  // mass-scaling interval (the steady part of the motion), from the displacement and time at the last pass.
  std::vector<double> reference_velocity, mean_velocity, u_at_last_pass;
  double t_at_last_pass = -1.0;

  // Thermal.
  std::vector<double> T;            ///< °C
  std::vector<double> H;            ///< J/kg
  std::vector<double> capacity;     ///< Σ ρ ∫N_a dV, kg (never mass-scaled)
  std::vector<double> inverse_capacity;  ///< 1/capacity (multiplied in the hot loop)
  std::vector<double> heat;         ///< heat flow into the node, W
  std::vector<std::int32_t> node_material;  ///< thermal material index per node
  std::vector<std::uint8_t> temperature_fixed;

  std::vector<Block> blocks;
  std::vector<ThermalMaterial> thermal_materials;
  std::vector<FixedTemperature> fixed_temperatures;
  std::vector<SurfaceHeat> surface_heat;
  std::vector<KinematicBc> kinematic_bcs;
  std::vector<Tie> ties;
  std::vector<SkewConstraint> skew_constraints;  ///< nodes on `symmetry` planes that are not coordinate planes
  std::vector<PressureLoad> pressures;
  OutOfPlane out_of_plane;

  /// For each node its cell corners in cell order: the one-rank nodal sum of set-up terms (CornerSum); a
  /// partitioned run sums across ranks instead (parallel/nodal_sum.hpp).
  CornerGather node_corners;
  int nodes_per_cell() const { return dim == 2 ? 4 : 8; }
};

/// Three components of node i of a nodal vector (u, v, a, f: [node*3 + d]).
inline double* node3(std::vector<double>& field, std::int32_t i) { return field.data() + static_cast<std::size_t>(i) * 3; }
inline const double* node3(const std::vector<double>& field, std::int32_t i) {
  return field.data() + static_cast<std::size_t>(i) * 3;
}

/// The nodal sum of set-up terms on one rank: model.node_corners in cell order.
CornerSum local_corner_sum(const Model& model);

/// Lumped capacity and physical mass Σ_e ρ ∫ N_a dV (also resets mass and mass_previous to them).
void lump_cell_masses(Model& model, const CornerSum& sum);
/// The surface-heat and pressure areas of the nodes this rank owns (Model::node_owned), summed over every
/// facet of their sets.
void lump_boundary_terms(Model& model, const CornerSum& sum);

/// The node of every corner slot (cell * nodes_per_cell + a), −1 where no block has the cell.
std::vector<std::int32_t> model_corner_nodes(const Model& model);

/// Recomputes inverse_mass and inverse_capacity after masses or capacities changed.
void refresh_inverses(Model& model);

}  // namespace meniscus
