// SPDX-License-Identifier: MIT
// The deck schema: the single declaration of every key (see deck_schema.hpp), and the docs generated from it.
//
// Defaults here must equal the member initialisers in deck.hpp; test_input checks that a minimal deck parses
// into default-constructed structs wherever it gives no value.
#include "meniscus/input/deck_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace meniscus {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr Range any{};
constexpr Range positive{0.0, inf, true, false};
constexpr Range non_negative{0.0, inf, false, false};
constexpr Range unit_interval{0.0, 1.0, false, false};
constexpr Range at_least(double lo) { return Range{lo, inf, false, false}; }

using K = KeyType;
using N = Need;

// clang-format off
constexpr KeyDescriptor schema[] = {
  // ------------------------------------------------------------------ mesh
  {"mesh", K::section, N::required, "", "", any, "",
   "The mesh: a gmsh file whose physical groups name the cell blocks, facet sets and node sets the deck refers to."},
  {"mesh.file", K::string, N::required, "", "", any, "",
   "A `.msh` (format 4) or `.geo` file, relative to the deck's folder. A `.geo` is meshed when the run starts."},
  {"mesh.scale", K::real, N::optional, "1.0", "", positive, "",
   "Coordinates are multiplied by this (1e-3 for a mesh drawn in mm)."},
  {"mesh.parameters", K::section, N::optional, "", "", any, "",
   "Overrides of the `.geo` file's `DefineNumber` values, by name: `parameters = { h = 1.0e-4, L = 0.03 }`."},
  {"mesh.parameters.*", K::real, N::optional, "", "", any, "",
   "One `DefineNumber` value, in the `.geo` file's units."},

  // ------------------------------------------------------------------ materials
  {"material", K::section, N::required, "", "", any, "",
   "One table `[material.NAME]` per material; blocks refer to materials by NAME."},
  {"material.*", K::section, N::optional, "", "", any, "",
   "A material. Property tables are `{ T = [...], value = [...] }` in °C with T strictly increasing (held "
   "constant outside); a plain number is a constant."},
  {"material.*.model", K::choice, N::optional, "\"elastic_plastic\"", "", any, "elastic_plastic|steel",
   "`elastic_plastic`: every property from the deck, rate-independent J2 with `yield_stress`. `steel`: the "
   "plain-carbon steel models; every property not given is generated (docs/materials.md)."},
  {"material.*.density", K::real, N::conditional, "", "kg/m³", positive, "",
   "Constant density (mass is conserved in the Lagrangian frame). Required for elastic_plastic."},
  {"material.*.conductivity", K::temperature_table, N::conditional, "", "W/(m K)", positive, "",
   "Thermal conductivity. Required for elastic_plastic."},
  {"material.*.specific_heat", K::temperature_table, N::conditional, "", "J/(kg K)", positive, "",
   "Specific heat without latent heat. With `latent_heat`, `solidus` and `liquidus` it builds the enthalpy "
   "table exactly (piecewise linear cp is integrated exactly, latent heat released linearly between solidus and "
   "liquidus). Give either this or `enthalpy` (elastic_plastic)."},
  {"material.*.latent_heat", K::real, N::conditional, "", "J/kg", non_negative, "",
   "Latent heat of solidification, also used by the thermal stable step (paper eq. 19). Required for "
   "elastic_plastic."},
  {"material.*.solidus", K::real, N::conditional, "", "°C", any, "",
   "Solidus temperature. Required for elastic_plastic; for steel, computed from the composition when neither "
   "this nor the grade gives it (Won & Thomas 2001)."},
  {"material.*.liquidus", K::real, N::conditional, "", "°C", any, "",
   "Liquidus temperature, greater than the solidus. Required for elastic_plastic; for steel, computed from the "
   "composition when neither this nor the grade gives it: 1536 − (78 C + 7.6 Si + 4.9 Mn + 34.4 P + 38 S)."},
  {"material.*.enthalpy", K::temperature_table, N::optional, "", "J/kg", any, "",
   "Enthalpy including latent heat, strictly increasing; the alternative to `specific_heat`. It must cover "
   "every temperature the run reaches (it is held constant outside)."},
  {"material.*.liquid_fraction", K::temperature_table, N::optional, "", "", unit_interval, "",
   "Liquid fraction. Default: linear from 0 at the solidus to 1 at the liquidus."},
  {"material.*.youngs_modulus", K::temperature_table, N::conditional, "", "Pa", positive, "",
   "Young's modulus. Required for elastic_plastic."},
  {"material.*.poisson_ratio", K::temperature_table, N::conditional, "", "", Range{-1.0, 0.5, true, true}, "",
   "Poisson's ratio. Required for elastic_plastic."},
  {"material.*.expansion", K::real, N::conditional, "", "1/K", any, "",
   "Secant thermal expansion coefficient α: thermal_strain(T) = α (min(T, solidus) − reference_temperature), "
   "frozen above the solidus. Give either this or `thermal_strain` (elastic_plastic)."},
  {"material.*.reference_temperature", K::real, N::optional, "", "°C", any, "",
   "Temperature of zero thermal strain. Default: the solidus."},
  {"material.*.thermal_strain", K::temperature_table, N::optional, "", "", any, "",
   "Linear thermal strain, used as given; the alternative to `expansion`."},
  {"material.*.yield_stress", K::temperature_table, N::conditional, "", "Pa", positive, "",
   "Yield stress of the elastic-perfectly-plastic model. Required for elastic_plastic, refused for steel."},
  {"material.*.grade", K::string, N::optional, "", "", any, "",
   "steel: a named composition applied before the other keys: `ultra_low_carbon` (0.003 %C), `low_carbon` "
   "(0.05), `peritectic` (0.12), `medium_carbon` (0.40), `high_carbon` (0.80), or `paper_0.27C`, the paper's "
   "steel with its published solidus 1411.79 °C and liquidus 1500.7 °C (docs/materials.md lists each "
   "composition)."},
  {"material.*.carbon", K::real, N::optional, "0.27", "wt%", Range{0.0, 2.0, true, false}, "",
   "steel: carbon content."},
  {"material.*.manganese", K::real, N::optional, "1.52", "wt%", Range{0.0, 3.0, false, false}, "",
   "steel: manganese content (enters the computed solidus and liquidus)."},
  {"material.*.silicon", K::real, N::optional, "0.34", "wt%", Range{0.0, 2.0, false, false}, "",
   "steel: silicon content (enters the computed solidus and liquidus)."},
  {"material.*.phosphorus", K::real, N::optional, "0.015", "wt%", Range{0.0, 0.2, false, false}, "",
   "steel: phosphorus content (enters the computed solidus and liquidus)."},
  {"material.*.sulfur", K::real, N::optional, "0.012", "wt%", Range{0.0, 0.2, false, false}, "",
   "steel: sulfur content (enters the computed solidus and liquidus)."},
  {"material.*.cooling_rate", K::real, N::optional, "10.0", "°C/s", positive, "",
   "steel: cooling rate through the mushy zone used for the computed solidus (Won & Thomas's microsegregation "
   "model; the solidus moves by about 4 °C per decade of rate)."},
  {"material.*.liquid_yield_stress", K::real, N::optional, "0.01e6", "Pa", positive, "",
   "steel: yield stress of the near-zero-strength J2 model above the solidus."},
  {"material.*.ferrite_switch", K::real, N::optional, "0.1", "", unit_interval, "",
   "steel: the δ-ferrite law acts where the (δ+α) share of the solid exceeds this."},
  {"material.*.ferrite_fraction", K::temperature_table, N::optional, "", "", unit_interval, "",
   "steel: (δ+α) share of the solid. Default: from the phase model (docs/materials.md)."},

  // ------------------------------------------------------------------ blocks
  {"block", K::section_array, N::required, "", "", any, "",
   "`[[block]]`: one per cell group of the mesh, giving its material and element options."},
  {"block[].group", K::string, N::required, "", "", any, "",
   "A physical group of the mesh dimension (cells)."},
  {"block[].material", K::string, N::required, "", "", any, "",
   "NAME of a `[material.NAME]` table."},
  {"block[].integration", K::choice, N::optional, "\"reduced\"", "", any, "full|reduced",
   "`full`: 2×2(×2) Gauss points. `reduced`: one point with Flanagan–Belytschko hourglass control (the paper "
   "found full integration under-predicts the surface stress)."},
  {"block[].plane", K::choice, N::optional, "\"generalized_plane_strain\"", "", any,
   "plane_strain|generalized_plane_strain",
   "2D meshes only: the out-of-plane condition (refused on a 3D mesh)."},
  {"block[].hourglass_stiffness", K::real, N::optional, "0.05", "", unit_interval, "",
   "Flanagan–Belytschko hourglass coefficient (reduced integration only)."},
  {"block[].skip_liquid", K::boolean, N::optional, "true", "", any, "",
   "Skip the mechanics of cells whose every node is above the liquidus."},

  // ------------------------------------------------------------------ initial conditions
  {"initial", K::section, N::optional, "", "", any, "", "Initial conditions."},
  {"initial.temperature", K::real, N::optional, "20.0", "°C", any, "", "Uniform initial temperature."},

  // ------------------------------------------------------------------ boundary conditions
  {"thermal_bc", K::section_array, N::optional, "", "", any, "",
   "`[[thermal_bc]]`: a thermal boundary condition. Surfaces without one are insulated."},
  {"thermal_bc[].group", K::string, N::required, "", "", any, "",
   "A facet set (flux, convection) or any node set (temperature)."},
  {"thermal_bc[].type", K::choice, N::required, "", "", any, "temperature|flux|convection",
   "`temperature`: prescribed nodal temperature. `flux`: heat flux into the body. `convection`: "
   "q = h(T) (ambient − T)."},
  {"thermal_bc[].value", K::time_table, N::conditional, "", "°C or W/m²", any, "",
   "Temperature (temperature) or flux into the body (flux) vs time in s. Required for those types."},
  {"thermal_bc[].h", K::temperature_table, N::conditional, "", "W/(m² K)", non_negative, "",
   "Heat transfer coefficient vs surface temperature. Required for convection."},
  {"thermal_bc[].ambient", K::real, N::conditional, "", "°C", any, "",
   "Sink temperature. Required for convection."},
  {"mechanical_bc", K::section_array, N::optional, "", "", any, "",
   "`[[mechanical_bc]]`: a mechanical boundary condition. Surfaces without one are traction free."},
  {"mechanical_bc[].group", K::string, N::required, "", "", any, "",
   "Any node set (fixed, displacement, velocity, tie) or a facet set (pressure)."},
  {"mechanical_bc[].type", K::choice, N::required, "", "", any, "fixed|displacement|velocity|tie|pressure|ferrostatic|symmetry",
   "`fixed`: zero displacement. `displacement`, `velocity`: prescribed vs time. `tie`: the nodes share one "
   "displacement (generalized plane strain by coupling, as in the paper). `pressure`: normal load. "
   "`ferrostatic`: a pressure p = ρ_l g (V_c t + meniscus_depth) built from the keys below. `symmetry`: a "
   "mirror plane of any orientation (zero displacement along `normal`, free in the plane), e.g. the diagonal "
   "of a square billet."},
  {"mechanical_bc[].components", K::choice_list, N::conditional, "", "", any, "x|y|z",
   "Constrained components; required except for pressure, ferrostatic and symmetry (a coordinate symmetry "
   "plane may also be `fixed` on its normal)."},
  {"mechanical_bc[].normal", K::point, N::conditional, "", "", any, "",
   "symmetry: normal of the mirror plane, [x, y] or [x, y, z], any length (it is normalized). Every node of the "
   "group must lie on one plane with this normal. Required for symmetry."},
  {"mechanical_bc[].value", K::time_table, N::conditional, "", "m, m/s or Pa", any, "",
   "Displacement, velocity or pressure (positive pushes inwards) vs time in s. Required for those types, "
   "refused for fixed and tie."},
  {"mechanical_bc[].casting_speed", K::real, N::conditional, "", "m/s", positive, "",
   "ferrostatic: casting speed V_c (the slice is V_c t below the meniscus). Required for ferrostatic, and for a "
   "pressure with `leading_edge` (its local time)."},
  {"mechanical_bc[].liquid_density", K::real, N::conditional, "", "kg/m³", positive, "",
   "ferrostatic: density ρ_l of the liquid steel. Required for ferrostatic."},
  {"mechanical_bc[].meniscus_depth", K::real, N::optional, "0.0", "m", any, "",
   "ferrostatic: depth of the slice below the meniscus at t = 0."},
  {"mechanical_bc[].gravity", K::real, N::optional, "9.81", "m/s²", positive, "",
   "ferrostatic: gravitational acceleration g."},
  {"mechanical_bc[].leading_edge", K::real, N::optional, "", "m", any, "",
   "ferrostatic (or pressure, with casting_speed) on a 3D piece with local time (paper eq. 29): the z of its "
   "leading edge, the section at the meniscus at t = 0 (z grows down the mold). A node at z is loaded with p at "
   "its local time t − t_in, t_in = (leading_edge − z)/casting_speed, and with p(0) before t_in."},

  // ------------------------------------------------------------------ mold contact
  {"contact", K::section_array, N::optional, "", "", any, "",
   "`[[contact]]`: a rigid mold against a strand surface: one-sided penalty contact, Coulomb friction and the gap "
   "heat transfer of paper eq. 28. The mold is one of: a polyline `mold` moved by `taper` and translation tables; "
   "a `[contact.funnel]`, a `[contact.rectangle]`, or `[[contact.profile]]` sections at a few depths, all of which "
   "change with the depth Z below the mold top (Z = meniscus_level + casting_speed · t, per node with "
   "`leading_edge`). In 3D the section is extruded along z. Every form is checked against the mesh: a mold that "
   "starts inside the strand is refused. See docs/funnel.md."},
  {"contact[].group", K::string, N::required, "", "", any, "",
   "Facet set of the strand surface that may touch the mold."},
  {"contact[].mold", K::point_list, N::conditional, "", "m", any, "",
   "Mold polyline at t = 0, `[[x, y], ...]`; the strand lies on the side of the mesh centroid. Required unless "
   "a funnel, rectangle or profile is given."},
  {"contact[].velocity_x", K::time_table, N::optional, "0.0", "m/s", any, "",
   "Polyline only: rigid translation velocity of the mold, x component, vs time (the mold moves by velocity, not "
   "displacement)."},
  {"contact[].velocity_y", K::time_table, N::optional, "0.0", "m/s", any, "",
   "Polyline only: rigid translation velocity of the mold, y component, vs time."},
  {"contact[].taper", K::real, N::optional, "0.0", "1/m", non_negative, "",
   "Polyline only: linear taper, the fraction of the mold width lost per metre below the meniscus. Every vertex P "
   "of the polyline moves to c + (P₀ − c)(1 − taper · casting_speed · t), c = `taper_center`: the mold shrinks "
   "uniformly towards c, each face moving inward at taper · casting_speed times its distance from c, corners "
   "keeping their shape (docs/billet.md, \"What the taper does\"). A `rectangle` has its own taper."},
  {"contact[].casting_speed", K::real, N::conditional, "0.0", "m/s", non_negative, "",
   "Casting speed V_c: turns a polyline's taper into a rate, and moves the slice down a depth-dependent mold "
   "(required, > 0, with funnel, rectangle or profile)."},
  {"contact[].taper_center", K::point, N::optional, "[0.0, 0.0]", "m", any, "",
   "Polyline only: centre of the taper shrink (the strand axis)."},
  {"contact[].meniscus_level", K::real, N::optional, "0.0", "m", non_negative, "",
   "Z_m: depth of the meniscus below the mold top. The slice (the leading edge of a 3D piece) is there at t = 0 "
   "and a depth-dependent section is evaluated at Z = Z_m + casting_speed · t."},
  {"contact[].leading_edge", K::real, N::optional, "", "m", any, "",
   "3D local time (paper eq. 29): the z of the piece's leading edge, the section at the meniscus at t = 0 (z "
   "grows down the mold). A node at z enters at t_in = (leading_edge − z)/casting_speed, is at depth "
   "Z_m + casting_speed (t − t_in) after that, and has no contact and no mold heat flow before. Depth-dependent "
   "sections only."},
  {"contact[].funnel", K::section, N::optional, "", "", any, "",
   "A funnel mold, quarter section x ≥ 0, y ≥ 0 (x = 0 and y = 0 mirror planes): wide face "
   "y = d_NF + C(Z) f(x) with the crown C(Z) = crown · max(0, 1 − Z/funnel_length); f = 1 on [0, inner_flat], "
   "two tangent circular arcs (circles at the meniscus) meeting at `inflection`, 0 from `outer_flat` to the narrow "
   "face x = half_width (1 − taper · Z), which meets the wide face in a sharp corner. Each wide-face point moves "
   "with v_y = −casting_speed · crown · f(x)/funnel_length (paper eqs. 30–31). Values of docs/funnel.md's case."},
  {"contact[].funnel.half_width", K::real, N::required, "", "m", positive, "",
   "w: half the slab width at the mold top (the narrow-face position x at Z = 0)."},
  {"contact[].funnel.narrow_face_thickness", K::real, N::required, "", "m", positive, "",
   "d_NF: half the strand thickness at the narrow face (and along the outer flats)."},
  {"contact[].funnel.crown", K::real, N::required, "", "m", non_negative, "",
   "C0 = d_CLT − d_NF: the funnel depth per wide face at the mold top (0: a flat, parallel mold)."},
  {"contact[].funnel.funnel_length", K::real, N::required, "", "m", positive, "",
   "L_f: depth below the mold top where the crown has gone."},
  {"contact[].funnel.inner_flat", K::real, N::required, "", "m", non_negative, "",
   "x1: end of the flat centre region (from the centreline)."},
  {"contact[].funnel.inflection", K::real, N::required, "", "m", positive, "",
   "x2: where the concave arc meets the convex one (inner_flat < inflection < outer_flat)."},
  {"contact[].funnel.outer_flat", K::real, N::required, "", "m", positive, "",
   "x3: start of the flat region next to the narrow face (outer_flat < half_width)."},
  {"contact[].funnel.taper", K::real, N::optional, "0.0", "1/m", non_negative, "",
   "Narrow-face taper: fraction of the width lost per metre of depth (each narrow face moves with "
   "−casting_speed · taper · half_width)."},
  {"contact[].rectangle", K::section, N::optional, "", "", any, "",
   "A rectangular mold with rounded corners centred on x = y = 0, shrinking with the taper about the axis: "
   "every wall point P at Z = 0 is at P (1 − taper · Z) at depth Z (the corner radius too)."},
  {"contact[].rectangle.half_width_x", K::real, N::required, "", "m", positive, "",
   "Half the section's width along x at the mold top."},
  {"contact[].rectangle.half_width_y", K::real, N::required, "", "m", positive, "",
   "Half the section's width along y at the mold top."},
  {"contact[].rectangle.corner_radius", K::real, N::optional, "0.0", "m", non_negative, "",
   "Corner radius at the mold top, below both half widths (0: sharp corners)."},
  {"contact[].rectangle.taper", K::real, N::optional, "0.0", "1/m", non_negative, "",
   "Fraction of the width lost per metre of depth."},
  {"contact[].profile", K::section_array, N::optional, "", "", any, "",
   "`[[contact.profile]]`: the general form, mold polylines at a few depths (strictly increasing, the same vertex "
   "count in each), interpolated linearly in depth and held beyond the first and last; each vertex moves with "
   "casting_speed times its slope in depth. The strand lies on the side of the mesh centroid."},
  {"contact[].profile[].depth", K::real, N::required, "", "m", any, "",
   "Z of this section below the mold top."},
  {"contact[].profile[].points", K::point_list, N::required, "", "m", any, "",
   "The section as a polyline `[[x, y], ...]`."},
  {"contact[].friction", K::real, N::optional, "0.1", "", non_negative, "",
   "Coulomb friction coefficient μ (the paper's 0.1)."},
  {"contact[].penalty_scale", K::real, N::optional, "1.0", "", positive, "",
   "Penalty stiffness k = scale · (λ+2μ) A / h of the adjacent cell; it enters mass scaling and the stable step."},
  {"contact[].mold_temperature", K::time_table, N::optional, "150.0", "°C", any, "",
   "Mold hot-face temperature vs time (the paper's constant 150 °C)."},
  {"contact[].critical_gap", K::real, N::optional, "1.0e-4", "m", positive, "",
   "d0 of eq. 28: gaps below it conduct like d0 (the paper's 0.1 mm)."},
  {"contact[].gas_conductivity", K::temperature_table, N::optional, "", "W/(m K)", positive, "",
   "Conductivity of the gap gas vs the mean of strand and mold temperatures. Default: air at 1 atm "
   "(Incropera Table A.4)."},
  {"contact[].contact_resistance", K::real, N::optional, "0.0", "m² K/W", non_negative, "",
   "R_c of eq. 28 (without h0: the contact value is eq. 28 at d0). Exclusive with h0."},
  {"contact[].h0", K::real, N::optional, "", "W/(m² K)", positive, "",
   "Gap law only (heat_transfer = \"gap\"): conductance of the touching interface, for gaps ≤ critical_gap. "
   "A wider gap adds its extra gas layer in series and radiation in parallel, "
   "h = 1/((d − d0)/k_gas + 1/(h0 − h_rad)) + h_rad: eq. 28 with R_c from continuity at d0. Air alone gives about 800 W/(m² K) at d0 = 0.1 mm (docs/funnel.md, docs/billet.md)."},
  {"contact[].strand_emissivity", K::real, N::optional, "0.8", "", Range{0.0, 1.0, true, false}, "",
   "Emissivity of the strand surface (radiation across the gap)."},
  {"contact[].mold_emissivity", K::real, N::optional, "0.5", "", Range{0.0, 1.0, true, false}, "",
   "Emissivity of the mold hot face."},
  {"contact[].damping", K::real, N::optional, "0.0", "s", non_negative, "",
   "Viscous contact damping, as the paper's implicit runs needed: a normal force −τ k ġ at the nodes closer to "
   "the mold than `damping_clearance`, k the penalty stiffness and ġ the gap rate over the step (a dashpot of "
   "τ k beside the spring). 0: none."},
  {"contact[].damping_clearance", K::real, N::optional, "1.0e-4", "m", positive, "",
   "Open gap below which the contact damping acts, fading linearly from full at contact to none here (the "
   "weight uses the gap at the start of the step)."},
  {"contact[].heat_transfer", K::choice, N::optional, "\"gap\"", "", any, "gap|flux|coefficient",
   "How heat crosses this contact. `gap`: the gap law of paper eq. 28 from the computed gap. `flux`: the "
   "prescribed `heat_flux` profile. `coefficient`: q = h (T_mold − T) with the prescribed "
   "`heat_transfer_coefficient`. The mechanics (penalty contact, friction, taper) are the same in every case."},
  {"contact[].heat_flux", K::time_table, N::conditional, "", "W/m²", any, "",
   "heat_transfer = \"flux\": heat flux out of the strand into the mold vs time (a measured mold heat-flux "
   "profile q(z) enters as q(t) with t = z / casting speed). Required for flux."},
  {"contact[].heat_transfer_coefficient", K::time_table, N::conditional, "", "W/(m² K)", non_negative, "",
   "heat_transfer = \"coefficient\": h vs time, q = h (mold_temperature − T) into the strand. Required for "
   "coefficient."},
  {"contact[].adjust", K::boolean, N::optional, "false", "", any, "",
   "A strand surface that starts behind this mold is refused unless this is true. Then the whole polyline is "
   "moved outward, every segment parallel to itself by the deepest initial penetration (so the deepest node "
   "just touches and no node starts inside), before the run; nothing else moves (cf. Abaqus's interference "
   "adjustment, which moves the nodes instead)."},

  // ------------------------------------------------------------------ time control
  {"time", K::section, N::required, "", "", any, "",
   "Time control: the integration method and its steps. Keys marked *explicit only* or *implicit only* are "
   "refused in the other method (docs/implicit.md, \"The implicit step\")."},
  {"time.end", K::real, N::required, "", "s", positive, "",
   "End time. Set by `--set time.end=T`, output times after T are dropped with a note (in the deck, an error)."},
  {"time.method", K::choice, N::optional, "\"explicit\"", "", any, "explicit|implicit",
   "`explicit`: central-difference mechanics with forward-Euler heat in one increment, mass-scaled (the paper's "
   "method). `implicit`: backward-Euler heat and quasi-static mechanics, each by Newton–Raphson with consistent "
   "tangents and a sparse direct solver, with adaptive steps; one rank only."},
  {"time.target_dt", K::time_table, N::optional, "0.0", "s", non_negative, "",
   "When > 0, variable mass scaling raises nodal masses so that the mechanical step reaches this. A table "
   "`{ t = [...], value = [...] }` (linear in simulated time, all values > 0) lets the step grow as the solid "
   "takes over, e.g. small while a nearly all-liquid slice holds no strain energy (see docs/billet.md). "
   "`\"auto\"`: mass scaling with the largest step that keeps the energy audit (energy_ratio_warning, "
   "added_mass_limit) at a sixteenth of its limits, chosen again at the end of every audit_window as the shell "
   "forms; the same on any rank count (docs/theory.md, \"The automatic step\"). A target above a tenth of "
   "time.end is refused (inertia would set the stresses)."},
  {"time.fixed_dt", K::real, N::optional, "0.0", "s", non_negative, "",
   "When > 0, forces this step without mass scaling; refused above the stable limit. Exclusive with target_dt."},
  {"time.mass_scaling_interval", K::integer, N::optional, "100", "steps", at_least(1), "",
   "Steps between recomputations of the scaled masses."},
  {"time.safety_factor", K::real, N::optional, "0.9", "", Range{0.0, 1.0, true, false}, "",
   "Applied to every stability limit."},
  {"time.thermal_subcycling", K::boolean, N::optional, "true", "", any, "",
   "Take thermal sub-steps inside one mechanical step when the thermal limit is lower."},
  {"time.bulk_viscosity", K::real, N::optional, "0.06", "", non_negative, "",
   "Linear bulk viscosity coefficient (damps volumetric ringing)."},
  {"time.energy_ratio_warning", K::real, N::optional, "0.05", "", positive, "",
   "The energy audit's limit on the kinetic / stored energy ratio KE/(SE + W_p), the kinetic energy of the mean "
   "motion over windows of audit_window steps, from the first step (the paper keeps it below 5 %)."},
  {"time.reference_motion", K::choice, N::optional, "\"rest\"", "", any, "rest|mold",
   "The quasi-static motion that mass scaling and the energy audit are taken relative to. `rest`: none (the "
   "step's KE is ½ Σ m v²). "
   "`mold`: at every node the velocity of the nearest mold surface point. A mold that pushes the strand sideways "
   "(a funnel: 2.7 mm/s at the centreline) carries it in a steady motion without acceleration, hence without "
   "inertial error, whose kinetic energy with scaled masses is nevertheless many times the strain energy; with "
   "`mold` the strand starts with that velocity (instead of being struck by the mold at t = 0), mass added by "
   "scaling moves with it, the step's KE is that of the unsteady motion, ½ Σ m (v − v̄)² with v̄ the mean "
   "velocity over the previous mass-scaling interval, and the audit's window motion is taken relative to the "
   "mold's (docs/theory.md)."},
  {"time.audit_window", K::integer, N::optional, "1000", "steps", at_least(1), "",
   "Steps per window of the energy audit: long against the ringing of a freshly solidified cell or of the "
   "slice on its supports (tens to hundreds of steps, whatever the step), whose to-and-fro motion the window's "
   "mean velocity leaves out. With target_dt = \"auto\" the step is chosen again at the end of each window."},
  {"time.added_mass_limit", K::real, N::optional, "1e9", "", positive, "",
   "The energy audit's limit on the added-mass ratio (Σm_s − Σm)/Σm. The verified cases run at 1e6-1e8 "
   "(docs/theory.md); beyond this limit nothing is verified."},
  {"time.audit", K::choice, N::optional, "\"fail\"", "", any, "fail|warn",
   "A run that ends with an audit peak above its limit: `fail` exits with code 5 (status \"audit failed\"), "
   "`warn` exits 0 with status \"completed outside the audit's limits\". Either way summary.json names the "
   "criterion, its peak and when it happened."},
  {"time.initial_dt", K::real, N::optional, "1.0e-4", "s", positive, "",
   "First step of the implicit method."},
  {"time.min_dt", K::real, N::optional, "1.0e-7", "s", positive, "",
   "A step cut back below this stops the run (exit 3, with the Newton residual history)."},
  {"time.max_dt", K::real, N::optional, "0.01", "s", positive, "",
   "Largest step (the paper's ABAQUS/Standard runs grew to 0.01 s)."},
  {"time.growth", K::real, N::optional, "1.5", "", Range{1.0, inf, false, false}, "",
   "The step grows by this factor after two easy steps in a row."},
  {"time.cutback", K::real, N::optional, "0.25", "", Range{0.0, 1.0, true, true}, "",
   "The step is multiplied by this and retried from the same state when a Newton solve fails."},
  {"time.easy_iterations", K::integer, N::optional, "4", "", at_least(1), "",
   "A step is easy when heat and mechanics each converged within this many Newton iterations."},
  {"time.max_iterations", K::integer, N::optional, "12", "", at_least(1), "",
   "Newton iterations (heat, and mechanics) before the step is cut back."},
  {"time.tolerance", K::real, N::optional, "1.0e-6", "", Range{0.0, 1.0, true, true}, "",
   "Mechanical equilibrium: the largest free residual over the step's force scale (the largest nodal sum of "
   "absolute element forces, loads, contact forces and reactions, over the step's iterates). ABAQUS/Standard's "
   "default is 5e-3 of its time-averaged force."},
  {"time.stabilization", K::real, N::optional, "1.0e-8", "", Range{0.0, 1.0, false, true}, "",
   "Springs ε K_ee (x_e − x_e^n) on every free equation, so that a solid part no condition holds (a shell floating "
   "on skipped liquid) has no rigid-body mode; ε K_ee Δx is the force error they add. 0: none."},
  {"time.coupling", K::choice, N::optional, "\"staggered\"", "", any, "staggered|iterated",
   "`staggered`: heat with the gaps of the last step, then mechanics with the new temperatures. `iterated`: "
   "both repeated in the step until the temperatures stop changing (the coupled backward-Euler solution)."},
  {"time.coupling_tolerance", K::real, N::optional, "1.0e-3", "K", positive, "",
   "iterated: stop when no nodal temperature moved more than this between two passes."},
  {"time.checkpoint_every", K::real, N::optional, "0.0", "s", non_negative, "",
   "Simulated time between checkpoints; 0 writes one only on SIGINT or failure."},
  {"time.progress_interval", K::real, N::optional, "1.0", "s (wall)", non_negative, "",
   "Wall-clock time between progress lines."},

  // ------------------------------------------------------------------ parallel
  {"parallel", K::section, N::optional, "", "", any, "", "Domain decomposition under mpirun (docs/parallel.md)."},
  {"parallel.solid_cell_weight", K::real, N::optional, "2.0", "", at_least(1.0), "",
   "Partition weight of a cell with solid or mushy material (some node below the liquidus) relative to a fully "
   "liquid one; METIS balances the summed weights. Measured: a solid cell costs 2.0-2.4 times a skipped liquid "
   "one (docs/parallel.md). 1 weighs every cell alike. Used wherever the partition is made from a state: at a "
   "restart and at every rebalance (at t = 0 every cell has the initial temperature)."},
  {"parallel.rebalance_interval", K::real, N::optional, "0.0", "s", non_negative, "",
   "Simulated time between repartitions from the current state, weighted by solid_cell_weight; 0 never. The "
   "results keep their bits (they do not depend on the partition), only the balance changes. Needs an output "
   "directory (the state moves through a checkpoint there)."},

  // ------------------------------------------------------------------ output
  {"output", K::section, N::optional, "", "", any, "", "What is written, and when."},
  {"output.interval", K::real, N::optional, "0.0", "s", non_negative, "",
   "Simulated time between field outputs; 0 writes only at `times` and at the end."},
  {"output.times", K::real_list, N::optional, "[]", "s", non_negative, "",
   "Output times, strictly increasing and not past time.end; the step is shortened to land on them."},
  {"output.fields", K::choice_list, N::optional,
   "[\"temperature\", \"displacement\", \"stress\", \"equivalent_plastic_strain\", \"liquid_fraction\"]", "", any,
   "temperature|displacement|velocity|stress|von_mises_stress|principal_stress|equivalent_plastic_strain|"
   "liquid_fraction|active_law|mass_scaling|gap|contact_pressure|heat_flux|gap_conductance|mold_normal",
   "Fields written to HDF5 (docs/output.md). `von_mises_stress` and `principal_stress` (three fields "
   "`principal_stress_1` ≥ `_2` ≥ `_3`) are per cell, Pa. `gap` (m), `contact_pressure` (Pa), `heat_flux` (W/m², "
   "out of the strand), `gap_conductance` (W/(m² K)) and `mold_normal` (the mold's unit normal towards the "
   "strand, for the tangential stress) are nodal, from the [[contact]] surfaces (0 away from them)."},
  {"output.probe", K::section_array, N::optional, "", "", any, "",
   "`[[output.probe]]`: values sampled along a line at every output."},
  {"output.probe[].name", K::string, N::required, "", "", any, "", "Unique name (the CSV file name)."},
  {"output.probe[].start", K::point, N::required, "", "m", any, "", "First point, [x, y] or [x, y, z]."},
  {"output.probe[].end", K::point, N::required, "", "m", any, "", "Last point."},
  {"output.probe[].points", K::integer, N::optional, "2", "", at_least(2), "", "Number of points, ends included."},
};
// clang-format on

std::string_view parent_of(std::string_view pattern) {
  const auto dot = pattern.rfind('.');
  if (dot == std::string_view::npos) return {};
  std::string_view p = pattern.substr(0, dot);
  return p;
}

std::string_view last_of(std::string_view pattern) {
  const auto dot = pattern.rfind('.');
  return dot == std::string_view::npos ? pattern : pattern.substr(dot + 1);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string type_text(const KeyDescriptor& k) {
  switch (k.type) {
    case K::section: return "table";
    case K::section_array: return "array of tables";
    case K::string: return "string";
    case K::real: return "number";
    case K::integer: return "integer";
    case K::boolean: return "boolean";
    case K::choice: return "string";
    case K::choice_list: return "array of strings";
    case K::real_list: return "array of numbers";
    case K::point: return "[x, y(, z)]";
    case K::temperature_table: return "number or {T, value}";
    case K::time_table: return "number or {t, value}";
    case K::point_list: return "array of [x, y]";
  }
  return "";
}

std::string need_text(const KeyDescriptor& k) {
  if (k.need == N::required) return "**required**";
  if (k.need == N::conditional) return "see text";
  if (!k.default_toml.empty()) return fmt::format("`{}`", k.default_toml);
  return "—";
}

std::string allowed_text(const KeyDescriptor& k) {
  if (!k.choices.empty()) {
    std::string s;
    std::string_view c = k.choices;
    while (!c.empty()) {
      const auto bar = c.find('|');
      if (!s.empty()) s += ", ";
      s += fmt::format("`{}`", c.substr(0, bar));
      c = bar == std::string_view::npos ? std::string_view{} : c.substr(bar + 1);
    }
    return s;
  }
  return k.range.unbounded() ? "" : k.range.str();
}

// Keys that belong to one integration method (time.method); the other refuses them. Patterns as in `schema`.
struct MethodKey {
  std::string_view path;
  KeyMethod method;
};
constexpr MethodKey method_keys[] = {
    {"time.target_dt", KeyMethod::explicit_only},       {"time.fixed_dt", KeyMethod::explicit_only},
    {"time.mass_scaling_interval", KeyMethod::explicit_only}, {"time.safety_factor", KeyMethod::explicit_only},
    {"time.thermal_subcycling", KeyMethod::explicit_only}, {"time.bulk_viscosity", KeyMethod::explicit_only},
    {"time.energy_ratio_warning", KeyMethod::explicit_only}, {"time.audit_window", KeyMethod::explicit_only},
    {"time.added_mass_limit", KeyMethod::explicit_only},     {"time.audit", KeyMethod::explicit_only},
    {"parallel.solid_cell_weight", KeyMethod::explicit_only}, {"parallel.rebalance_interval", KeyMethod::explicit_only},
    // The implicit contact works on polylines only (at one depth); mass scaling has no reference motion there.
    {"time.reference_motion", KeyMethod::explicit_only},
    {"contact[].funnel", KeyMethod::explicit_only},     {"contact[].rectangle", KeyMethod::explicit_only},
    {"contact[].profile", KeyMethod::explicit_only},    {"contact[].meniscus_level", KeyMethod::explicit_only},
    {"contact[].leading_edge", KeyMethod::explicit_only}, {"mechanical_bc[].leading_edge", KeyMethod::explicit_only},
    {"time.initial_dt", KeyMethod::implicit_only},      {"time.min_dt", KeyMethod::implicit_only},
    {"time.max_dt", KeyMethod::implicit_only},          {"time.growth", KeyMethod::implicit_only},
    {"time.cutback", KeyMethod::implicit_only},         {"time.easy_iterations", KeyMethod::implicit_only},
    {"time.max_iterations", KeyMethod::implicit_only},  {"time.tolerance", KeyMethod::implicit_only},
    {"time.coupling", KeyMethod::implicit_only},        {"time.stabilization", KeyMethod::implicit_only},        {"time.coupling_tolerance", KeyMethod::implicit_only},
    {"contact[].damping", KeyMethod::implicit_only},    {"contact[].damping_clearance", KeyMethod::implicit_only},
};

}  // namespace

KeyMethod key_method(std::string_view pattern) {
  for (const MethodKey& k : method_keys)
    if (k.path == pattern) return k.method;
  return KeyMethod::both;
}

std::string Range::str() const {
  const bool has_lo = lo != -inf, has_hi = hi != inf;
  if (has_lo && has_hi)
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {}", lo_open ? ">" : "≥", lo);
  if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "≤", hi);
  return "any";
}

std::span<const KeyDescriptor> deck_schema() { return schema; }

const KeyDescriptor* find_key(std::string_view pattern) {
  for (const auto& k : schema)
    if (k.path == pattern) return &k;
  return nullptr;
}

const KeyDescriptor* find_child_key(std::string_view parent, std::string_view key) {
  const std::string prefix = parent.empty() ? std::string{} : std::string(parent) + ".";
  if (const auto* k = find_key(prefix + std::string(key))) return k;
  return find_key(prefix + "*");
}

std::string nearest_child_key(std::string_view parent, std::string_view key) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& k : schema) {
    if (parent_of(k.path) != parent) continue;
    const std::string_view name = last_of(k.path);
    if (name == "*") continue;
    const std::size_t d = edit_distance(key, name);
    if (d < best_d) best_d = d, best = std::string(name);
  }
  // A suggestion is only useful when it is close: at most a third of the letters differ.
  return best_d <= std::max<std::size_t>(2, key.size() / 3) ? best : std::string{};
}

std::string deck_reference_markdown() {
  std::string md;
  for (const auto& k : schema) {
    if (k.type == K::section || k.type == K::section_array) {
      const bool top = parent_of(k.path).empty();
      md += fmt::format("\n{} `{}`{}\n\n{}\n", top ? "###" : "####",
                        k.type == K::section_array ? fmt::format("[[{}]]", k.path) : fmt::format("[{}]", k.path),
                        k.need == N::required ? " (required)" : "", k.doc);
      bool has_keys = false;
      for (const auto& c : schema)
        if (parent_of(c.path) == k.path || parent_of(c.path) == std::string(k.path) + "[]")
          has_keys = has_keys || (c.type != K::section && c.type != K::section_array);
      if (has_keys)
        md += "\n| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
      continue;
    }
    const KeyMethod method = key_method(k.path);
    const std::string_view only = method == KeyMethod::explicit_only   ? "*Explicit only.* "
                                  : method == KeyMethod::implicit_only ? "*Implicit only.* "
                                                                       : "";
    md += fmt::format("| `{}` | {} | {} | {} | {} | {}{} |\n", k.path, type_text(k), need_text(k), k.unit,
                      allowed_text(k), only, k.doc);
  }
  return md;
}

}  // namespace meniscus
