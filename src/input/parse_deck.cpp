// SPDX-License-Identifier: MIT
// parse_deck: TOML file → overrides → schema check → plain Deck structs with every table built.
//
// Order matters for the messages a user sees: syntax errors first, then overrides, then unknown keys anywhere
// in the tree, then each section in deck order, then the checks that span sections (a block's material exists,
// output times within time.end). Material tables that need the deck's whole temperature range (the enthalpy
// table must cover every temperature the run can reach) are built last.
#include "meniscus/input/parse_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include "meniscus/core/error.hpp"
#include "meniscus/input/material_tables.hpp"
#include "meniscus/input/sanity_checks.hpp"
#include "toml_reader.hpp"

#include "meniscus/material/steel_properties.hpp"
#include "meniscus/material/steel_solidification.hpp"

namespace meniscus {
namespace {

using input_detail::Section;
using input_detail::TomlReader;

/// Deck inputs that become tables only once the deck's temperature range is known.
struct PendingMaterial {
  std::optional<Table1D> specific_heat;
  std::optional<double> expansion;
  std::optional<double> reference_temperature;
};

MeshConfig read_mesh(const TomlReader& r, const Section& root, const std::filesystem::path& deck_dir) {
  const Section s = r.section(root, "mesh");
  MeshConfig m;
  const std::string file = r.string(s, "file");
  const toml::node* file_node = r.node(s, "file");
  m.where = r.ref(file_node ? file_node : s.anchor, s.child("file"));
  m.file = std::filesystem::path(file);
  if (m.file.is_relative()) m.file = (deck_dir / m.file).lexically_normal();
  const std::string ext = m.file.extension().string();
  if (ext != ".msh" && ext != ".geo")
    r.fail(file_node, s.child("file"), fmt::format("expected a .msh or .geo file, got '{}'", file));
  if (!std::filesystem::is_regular_file(m.file))
    r.fail(file_node, s.child("file"), fmt::format("mesh file not found: {}", m.file.string()));
  m.scale = r.real(s, "scale");
  const Section p = r.section(s, "parameters");
  if (p.table)
    for (const auto& [k, n] : *p.table) m.parameters.emplace_back(std::string(k.str()), r.real(p, k.str()));
  return m;
}

MaterialConfig read_material(const TomlReader& r, const Section& s, std::string name, PendingMaterial& pending) {
  MaterialConfig m;
  m.name = std::move(name);
  m.where = r.ref(s.anchor, s.path);
  m.model = r.choice(s, "model") == "steel" ? MaterialModel::steel : MaterialModel::elastic_plastic;
  const bool steel = m.model == MaterialModel::steel;

  // Which keys belong to which model, and which are alternatives to each other.
  if (steel) {
    r.refuse(s, "yield_stress", "applies to model = \"elastic_plastic\" only (steel has its own laws)");
  } else {
    for (const char* k : {"grade", "carbon", "manganese", "silicon", "phosphorus", "sulfur", "cooling_rate",
                          "liquid_yield_stress", "ferrite_switch", "ferrite_fraction"})
      r.refuse(s, k, "applies to model = \"steel\" only");
  }
  if (r.has(s, "specific_heat"))
    r.refuse(s, "enthalpy", "give either specific_heat (with latent_heat) or enthalpy, not both");
  if (r.has(s, "expansion")) r.refuse(s, "thermal_strain", "give either expansion or thermal_strain, not both");
  if (!steel) {
    for (const char* k : {"density", "conductivity", "latent_heat", "solidus", "liquidus", "youngs_modulus",
                          "poisson_ratio", "yield_stress"})
      if (!r.has(s, k)) r.fail_missing(s, k, "model = elastic_plastic");
    if (!r.has(s, "specific_heat") && !r.has(s, "enthalpy"))
      r.fail_missing(s, "specific_heat", "or enthalpy, for model = elastic_plastic");
    if (!r.has(s, "expansion") && !r.has(s, "thermal_strain"))
      r.fail_missing(s, "expansion", "or thermal_strain, for model = elastic_plastic");
  }

  // A grade preset first, so that every explicit key below overrides it.
  if (steel && r.has(s, "grade")) {
    const std::string grade = r.string(s, "grade");
    if (!apply_steel_grade(grade, m))
      r.fail(r.node(s, "grade"), s.child("grade"),
             fmt::format("unknown steel grade '{}' (grades: {})", grade, steel_grade_names()));
  }
  if (steel) {
    if (r.has(s, "carbon")) m.steel.carbon = r.real(s, "carbon");
    if (r.has(s, "manganese")) m.steel.manganese = r.real(s, "manganese");
    if (r.has(s, "silicon")) m.steel.silicon = r.real(s, "silicon");
    if (r.has(s, "phosphorus")) m.steel.phosphorus = r.real(s, "phosphorus");
    if (r.has(s, "sulfur")) m.steel.sulfur = r.real(s, "sulfur");
    if (r.has(s, "cooling_rate")) m.steel.cooling_rate = r.real(s, "cooling_rate");
    if (r.has(s, "liquid_yield_stress")) m.steel.liquid_yield_stress = r.real(s, "liquid_yield_stress");
    if (r.has(s, "ferrite_switch")) m.steel.ferrite_switch = r.real(s, "ferrite_switch");
    if (auto t = r.optional_table(s, "ferrite_fraction")) m.steel.ferrite_fraction = *t;
    if (auto t = r.optional_real(s, "reference_temperature")) m.steel.reference_temperature = *t;
  }

  ThermalProperties& th = m.thermal;
  if (auto v = r.optional_real(s, "density")) th.density = *v;
  if (auto v = r.optional_real(s, "latent_heat")) th.latent_heat = *v;
  if (auto v = r.optional_real(s, "solidus")) th.solidus = *v;
  if (auto v = r.optional_real(s, "liquidus")) th.liquidus = *v;
  if (r.has(s, "solidus") && r.has(s, "liquidus") && !(th.liquidus > th.solidus))
    r.fail(r.node(s, "liquidus"), s.child("liquidus"),
           fmt::format("must be greater than the solidus (got {} °C, solidus {} °C)", th.liquidus, th.solidus));
  if (steel) {
    // What neither the deck nor the grade gives follows from the composition (Won & Thomas 2001).
    const SteelComposition c{m.steel.carbon, m.steel.manganese, m.steel.silicon, m.steel.phosphorus, m.steel.sulfur};
    if (!(th.liquidus > 0.0)) th.liquidus = won_thomas_liquidus(c);
    if (!(th.solidus > 0.0)) {
      try {
        th.solidus = won_thomas_solidus(c, m.steel.cooling_rate);
      } catch (const std::invalid_argument&) {
        r.fail(r.node(s, "carbon"), s.child("carbon"),
               fmt::format("the composition ({} %C) is outside the range of the computed solidus; give solidus",
                           m.steel.carbon));
      }
    }
  }
  if (steel && !(th.liquidus > th.solidus)) {
    const char* k = r.has(s, "liquidus") ? "liquidus" : "solidus";
    r.fail(r.node(s, k), s.child(k),
           fmt::format("the liquidus must be above the solidus (solidus {} °C, liquidus {} °C{})", th.solidus,
                       th.liquidus, r.has(s, "grade") ? " with the grade" : ", the other computed from the composition"));
  }
  if (auto t = r.optional_table(s, "conductivity")) th.conductivity = *t;
  if (auto t = r.optional_table(s, "enthalpy")) {
    if (t->is_constant() || !t->is_increasing())
      r.fail(r.node(s, "enthalpy"), s.child("enthalpy.value"),
             "must be strictly increasing (a table of at least two points, latent heat included)");
    th.enthalpy = *t;
  }
  if (auto t = r.optional_table(s, "liquid_fraction")) th.liquid_fraction = *t;
  if (auto t = r.optional_table(s, "youngs_modulus")) m.elastic.youngs_modulus = *t;
  if (auto t = r.optional_table(s, "poisson_ratio")) m.elastic.poisson_ratio = *t;
  if (auto t = r.optional_table(s, "thermal_strain")) m.elastic.thermal_strain = *t;
  if (auto t = r.optional_table(s, "yield_stress")) m.yield_stress = *t;

  pending.specific_heat = r.optional_table(s, "specific_heat");
  pending.expansion = r.optional_real(s, "expansion");
  pending.reference_temperature = r.optional_real(s, "reference_temperature");
  return m;
}

/// Every property table complete: steel tables generated, enthalpy and thermal strain built from scalars.
void finish_material(MaterialConfig& m, const PendingMaterial& p, double t_lo, double t_hi) {
  if (m.model == MaterialModel::steel) resolve_steel_tables(m);
  ThermalProperties& th = m.thermal;
  if (p.specific_heat)
    th.enthalpy = enthalpy_from_specific_heat(*p.specific_heat, th.latent_heat, th.solidus, th.liquidus, t_lo, t_hi);
  if (th.liquid_fraction.empty()) th.liquid_fraction = linear_liquid_fraction(th.solidus, th.liquidus);
  if (p.expansion)
    m.elastic.thermal_strain =
        thermal_strain_from_expansion(*p.expansion, p.reference_temperature.value_or(th.solidus), th.solidus, t_lo);
}

BlockConfig read_block(const TomlReader& r, const Section& s, const Deck& deck) {
  BlockConfig b;
  b.group = r.string(s, "group");
  b.where = r.ref(r.node(s, "group"), s.child("group"));
  b.material = r.string(s, "material");
  if (!deck.find_material(b.material)) {
    std::string names;
    for (const auto& m : deck.materials) names += (names.empty() ? "" : ", ") + m.name;
    r.fail(r.node(s, "material"), s.child("material"),
           fmt::format("no [material.{}] in the deck (materials: {})", b.material, names.empty() ? "none" : names));
  }
  b.integration = r.choice(s, "integration") == "full" ? Integration::full : Integration::reduced;
  b.plane = r.choice(s, "plane") == "plane_strain" ? PlaneMode::plane_strain : PlaneMode::generalized_plane_strain;
  b.plane_given = r.has(s, "plane");
  b.hourglass_stiffness = r.real(s, "hourglass_stiffness");
  b.skip_liquid = r.boolean(s, "skip_liquid");
  return b;
}

ThermalBc read_thermal_bc(const TomlReader& r, const Section& s) {
  ThermalBc bc;
  bc.group = r.string(s, "group");
  bc.where = r.ref(r.node(s, "group"), s.child("group"));
  const std::string type = r.choice(s, "type");
  if (type == "convection") {
    bc.kind = ThermalBcKind::convection;
    r.refuse(s, "value", "does not apply to type = \"convection\" (give h and ambient)");
    for (const char* k : {"h", "ambient"})
      if (!r.has(s, k)) r.fail_missing(s, k, "type = \"convection\"");
    bc.h = r.table(s, "h");
    bc.ambient = r.real(s, "ambient");
  } else {
    bc.kind = type == "flux" ? ThermalBcKind::flux : ThermalBcKind::temperature;
    for (const char* k : {"h", "ambient"}) r.refuse(s, k, "only applies to type = \"convection\"");
    if (!r.has(s, "value")) r.fail_missing(s, "value", fmt::format("type = \"{}\"", type));
    bc.value = r.table(s, "value");
    if (bc.kind == ThermalBcKind::temperature && bc.value.min_value() < input_detail::absolute_zero)
      r.fail(r.node(s, "value"), s.child("value"),
             fmt::format("{} °C is below absolute zero ({} °C)", bc.value.min_value(), input_detail::absolute_zero));
  }
  return bc;
}

/// Ferrostatic pressure (paper §4): p = ρ_l g z(t), z = V_c t + meniscus_depth, as a `pressure` load. The table
/// is linear in t, so two points far apart represent it exactly within the run.
MechanicalBc read_ferrostatic(const TomlReader& r, const Section& s, MechanicalBc bc) {
  r.refuse(s, "components", "does not apply to type = \"ferrostatic\" (it acts along the facet normal)");
  r.refuse(s, "value", "does not apply to type = \"ferrostatic\" (the pressure follows from casting_speed, "
           "liquid_density and meniscus_depth)");
  for (const char* k : {"casting_speed", "liquid_density"})
    if (!r.has(s, k)) r.fail_missing(s, k, "type = \"ferrostatic\"");
  const double vc = r.real(s, "casting_speed"), rho = r.real(s, "liquid_density");
  const double z0 = r.real(s, "meniscus_depth"), g = r.real(s, "gravity");
  const double t_far = 1.0e6;  // s
  bc.kind = MechanicalBcKind::pressure;
  bc.value = Table1D({0.0, t_far}, {rho * g * z0, rho * g * (z0 + vc * t_far)});
  if (auto z = r.optional_real(s, "leading_edge")) bc.local_time = LocalTime{true, vc, *z};
  return bc;
}

FunnelMold read_funnel(const TomlReader& r, const Section& f, double meniscus_level) {
  FunnelMold m;
  m.half_width = r.real(f, "half_width");
  m.narrow_face_thickness = r.real(f, "narrow_face_thickness");
  m.crown = r.real(f, "crown");
  m.funnel_length = r.real(f, "funnel_length");
  m.inner_flat = r.real(f, "inner_flat");
  m.inflection = r.real(f, "inflection");
  m.outer_flat = r.real(f, "outer_flat");
  m.taper = r.real(f, "taper");
  m.reference_depth = meniscus_level;
  // The break points in order: 0 ≤ x1 < x2 < x3 < w.
  if (!(m.inflection > m.inner_flat))
    r.fail(r.node(f, "inflection"), f.child("inflection"),
           fmt::format("break points out of order: must be greater than inner_flat (got {} m, inner_flat {} m)",
                       m.inflection, m.inner_flat));
  if (!(m.outer_flat > m.inflection))
    r.fail(r.node(f, "outer_flat"), f.child("outer_flat"),
           fmt::format("break points out of order: must be greater than inflection (got {} m, inflection {} m)",
                       m.outer_flat, m.inflection));
  if (!(m.half_width > m.outer_flat))
    r.fail(r.node(f, "half_width"), f.child("half_width"),
           fmt::format("break points out of order: must be greater than outer_flat (got {} m, outer_flat {} m)",
                       m.half_width, m.outer_flat));
  // Two tangent arcs with horizontal ends describe a crown up to the transition's width (a 90° meeting angle).
  if (!(m.crown < m.outer_flat - m.inner_flat))
    r.fail(r.node(f, "crown"), f.child("crown"),
           fmt::format("must be less than outer_flat − inner_flat = {} m for the two arcs (got {} m)",
                       m.outer_flat - m.inner_flat, m.crown));
  return m;
}

RectangleMold read_rectangle(const TomlReader& r, const Section& q) {
  RectangleMold m;
  m.half_width_x = r.real(q, "half_width_x");
  m.half_width_y = r.real(q, "half_width_y");
  m.corner_radius = r.real(q, "corner_radius");
  m.taper = r.real(q, "taper");
  if (!(m.corner_radius < std::min(m.half_width_x, m.half_width_y)))
    r.fail(r.node(q, "corner_radius"), q.child("corner_radius"),
           fmt::format("must be less than both half widths (got {} m)", m.corner_radius));
  return m;
}

ProfileMold read_profiles(const TomlReader& r, const std::vector<Section>& sections) {
  ProfileMold m;
  for (const Section& p : sections) {
    const double z = r.real(p, "depth");
    if (!m.depths.empty() && !(z > m.depths.back()))
      r.fail(r.node(p, "depth"), p.child("depth"),
             fmt::format("depths out of order: must be greater than the previous profile's {} m (got {} m)",
                         m.depths.back(), z));
    std::vector<std::array<double, 2>> pts;
    for (const auto& v : r.point_list(p, "points")) pts.push_back({v[0], v[1]});
    if (!m.points.empty() && pts.size() != m.points.front().size())
      r.fail(r.node(p, "points"), p.child("points"),
             fmt::format("has {} points, the first profile {} (every depth needs the same vertices)", pts.size(),
                         m.points.front().size()));
    m.depths.push_back(z);
    m.points.push_back(std::move(pts));
  }
  return m;
}

ContactConfig read_contact(const TomlReader& r, const Section& s) {
  ContactConfig c;
  c.group = r.string(s, "group");
  c.where = r.ref(r.node(s, "group"), s.child("group"));
  // Exactly one mold form.
  const Section funnel = r.section(s, "funnel"), rectangle = r.section(s, "rectangle");
  const std::vector<Section> profiles = r.section_array(s, "profile");
  const char* forms[] = {"mold", "funnel", "rectangle", "profile"};
  const char* given = nullptr;
  for (const char* k : forms)
    if (r.has(s, k)) {
      if (given)
        r.fail(r.node(s, k), s.child(k), fmt::format("give one mold form: {} is already given", s.child(given)));
      given = k;
    }
  if (!given) r.fail_missing(s, "mold", "or a funnel, rectangle or profile");
  const bool polyline = std::string_view(given) == "mold";
  c.casting_speed = r.real(s, "casting_speed");
  c.meniscus_level = r.real(s, "meniscus_level");
  if (polyline) {
    c.mold = r.point_list(s, "mold");
    c.velocity_x = r.table(s, "velocity_x");
    c.velocity_y = r.table(s, "velocity_y");
    c.taper = r.real(s, "taper");
    if (c.taper > 0.0 && !(c.casting_speed > 0.0))
      r.fail_missing(s, "casting_speed", "a taper needs the casting speed to become a rate");
    c.taper_center = r.point(s, "taper_center");
    for (const char* k : {"meniscus_level", "leading_edge"})
      r.refuse(s, k, "applies to a depth-dependent mold (funnel, rectangle or profile), not to a polyline");
  } else {
    for (const char* k : {"velocity_x", "velocity_y", "taper", "taper_center"})
      r.refuse(s, k, fmt::format("applies to a polyline mold only (the {} form gives its own motion)", given));
    r.refuse(s, "adjust", fmt::format("applies to a polyline mold only (a {} section must start on or outside the "
                                      "strand: correct its dimensions)", given));
    if (!(c.casting_speed > 0.0))
      r.fail(r.node(s, "casting_speed") ? r.node(s, "casting_speed") : s.anchor, s.child("casting_speed"),
             fmt::format("a {} mold needs casting_speed > 0 (the slice moves down it)", given));
    const toml::node* at = r.node(s, given);
    c.profile_where = r.ref(at, s.child(given));
    if (funnel.table) c.profile = read_funnel(r, funnel, c.meniscus_level);
    if (rectangle.table) c.profile = read_rectangle(r, rectangle);
    if (!profiles.empty()) c.profile = read_profiles(r, profiles);
    if (auto z = r.optional_real(s, "leading_edge")) c.local_time = LocalTime{true, c.casting_speed, *z};
  }
  c.friction = r.real(s, "friction");
  c.penalty_scale = r.real(s, "penalty_scale");
  c.mold_temperature = r.table(s, "mold_temperature");
  c.critical_gap = r.real(s, "critical_gap");
  if (auto t = r.optional_table(s, "gas_conductivity")) c.gas_conductivity = *t;
  c.contact_resistance = r.real(s, "contact_resistance");
  if (auto h0 = r.optional_real(s, "h0")) {
    r.refuse(s, "contact_resistance", "give either h0 or contact_resistance: with h0, R_c follows from continuity at d0");
    c.contact_conductance = *h0;
  }
  c.strand_emissivity = r.real(s, "strand_emissivity");
  c.mold_emissivity = r.real(s, "mold_emissivity");
  c.damping = r.real(s, "damping");
  c.damping_clearance = r.real(s, "damping_clearance");
  const std::string heat = r.choice(s, "heat_transfer");
  c.heat = heat == "flux" ? ContactHeat::flux : heat == "coefficient" ? ContactHeat::coefficient : ContactHeat::gap_law;
  if (c.heat != ContactHeat::gap_law)
    for (const char* k : {"critical_gap", "gas_conductivity", "contact_resistance", "h0", "strand_emissivity",
                          "mold_emissivity"})
      r.refuse(s, k, fmt::format("belongs to the gap law; heat_transfer = \"{}\" replaces it", heat));
  if (c.heat == ContactHeat::flux)
    r.refuse(s, "mold_temperature", "does not apply to heat_transfer = \"flux\" (the flux is prescribed)");
  if (c.heat != ContactHeat::flux) r.refuse(s, "heat_flux", "only applies to heat_transfer = \"flux\"");
  if (c.heat != ContactHeat::coefficient)
    r.refuse(s, "heat_transfer_coefficient", "only applies to heat_transfer = \"coefficient\"");
  if (c.heat == ContactHeat::flux) {
    if (!r.has(s, "heat_flux")) r.fail_missing(s, "heat_flux", "heat_transfer = \"flux\"");
    c.heat_flux = r.table(s, "heat_flux");
  }
  if (c.heat == ContactHeat::coefficient) {
    if (!r.has(s, "heat_transfer_coefficient"))
      r.fail_missing(s, "heat_transfer_coefficient", "heat_transfer = \"coefficient\"");
    c.heat_transfer_coefficient = r.table(s, "heat_transfer_coefficient");
  }
  c.adjust = r.boolean(s, "adjust");
  return c;
}

MechanicalBc read_mechanical_bc(const TomlReader& r, const Section& s) {
  MechanicalBc bc;
  bc.group = r.string(s, "group");
  bc.where = r.ref(r.node(s, "group"), s.child("group"));
  const std::string type = r.choice(s, "type");
  bc.kind = type == "fixed"          ? MechanicalBcKind::fixed
            : type == "displacement" ? MechanicalBcKind::displacement
            : type == "velocity"     ? MechanicalBcKind::velocity
            : type == "tie"          ? MechanicalBcKind::tie
            : type == "symmetry"     ? MechanicalBcKind::symmetry
                                     : MechanicalBcKind::pressure;
  if (type == "ferrostatic") return read_ferrostatic(r, s, std::move(bc));
  if (type != "symmetry") r.refuse(s, "normal", "only applies to type = \"symmetry\"");
  if (type == "symmetry") {
    r.refuse(s, "components", "does not apply to type = \"symmetry\" (it constrains the displacement along normal)");
    r.refuse(s, "value", "does not apply to type = \"symmetry\"");
    if (!r.has(s, "normal")) r.fail_missing(s, "normal", "type = \"symmetry\"");
    bc.normal = r.point(s, "normal");
    bc.normal_where = r.ref(r.node(s, "normal"), s.child("normal"));
    const double len = std::sqrt(bc.normal[0] * bc.normal[0] + bc.normal[1] * bc.normal[1] + bc.normal[2] * bc.normal[2]);
    if (!(len > 0.0) || !std::isfinite(len)) r.fail(r.node(s, "normal"), s.child("normal"), "must be a non-zero vector");
    // Normalised once: a normal that is already unit to rounding (the deck echo's) is kept as it is, so that the
    // echo parses to the same bits (dividing again by a length one ulp off 1 would move them).
    if (std::abs(len - 1.0) > 4.0 * std::numeric_limits<double>::epsilon())
      for (double& c : bc.normal) c /= len;
    return bc;
  }
  for (const char* k : {"liquid_density", "meniscus_depth", "gravity"})
    r.refuse(s, k, "only applies to type = \"ferrostatic\"");
  if (bc.kind != MechanicalBcKind::pressure)
    for (const char* k : {"casting_speed", "leading_edge"})
      r.refuse(s, k, "only applies to type = \"ferrostatic\" (or to a pressure with leading_edge: its local time)");
  if (bc.kind == MechanicalBcKind::pressure) {
    r.refuse(s, "components", "does not apply to type = \"pressure\" (it acts along the facet normal)");
    // A pressure at each node's local time (the resolved form of a ferrostatic load with local time).
    if (auto z = r.optional_real(s, "leading_edge")) {
      if (!r.has(s, "casting_speed")) r.fail_missing(s, "casting_speed", "a pressure with leading_edge");
      bc.local_time = LocalTime{true, r.real(s, "casting_speed"), *z};
    } else {
      r.refuse(s, "casting_speed", "only applies to type = \"ferrostatic\" (or to a pressure with leading_edge: its "
               "local time)");
    }
  } else {
    if (!r.has(s, "components")) r.fail_missing(s, "components", fmt::format("type = \"{}\"", type));
    const auto comps = r.choice_list(s, "components");
    if (comps.empty()) r.fail(r.node(s, "components"), s.child("components"), "needs at least one of x, y, z");
    for (const auto& c : comps) bc.components[static_cast<std::size_t>(c[0] - 'x')] = true;
  }
  if (bc.kind == MechanicalBcKind::fixed || bc.kind == MechanicalBcKind::tie)
    r.refuse(s, "value", fmt::format("does not apply to type = \"{}\"", type));
  else if (!r.has(s, "value"))
    r.fail_missing(s, "value", fmt::format("type = \"{}\"", type));
  else
    bc.value = r.table(s, "value");
  return bc;
}

/// time.method, read before anything else of the deck: it decides which keys the deck may have.
TimeMethod read_method(const TomlReader& r, const Section& root, SourceRef& where) {
  const Section s = r.section(root, "time");
  const toml::node* n = r.node(s, "method");
  where = r.ref(n ? n : s.anchor, s.child("method"));
  return r.choice(s, "method") == "implicit" ? TimeMethod::implicit_static : TimeMethod::explicit_dynamic;
}

ImplicitControl read_implicit(const TomlReader& r, const Section& s) {
  ImplicitControl c;
  c.initial_dt = r.real(s, "initial_dt");
  c.min_dt = r.real(s, "min_dt");
  c.max_dt = r.real(s, "max_dt");
  if (c.min_dt > c.max_dt)
    r.fail(r.node(s, "min_dt") ? r.node(s, "min_dt") : r.node(s, "max_dt"), s.child("min_dt"),
           fmt::format("must not exceed time.max_dt = {} s (got {} s)", c.max_dt, c.min_dt));
  c.growth = r.real(s, "growth");
  c.cutback = r.real(s, "cutback");
  c.easy_iterations = r.integer(s, "easy_iterations");
  c.max_iterations = r.integer(s, "max_iterations");
  c.tolerance = r.real(s, "tolerance");
  c.stabilization = r.real(s, "stabilization");
  c.coupling = r.choice(s, "coupling") == "iterated" ? Coupling::iterated : Coupling::staggered;
  c.coupling_tolerance = r.real(s, "coupling_tolerance");
  return c;
}

TimeControl read_time(const TomlReader& r, const Section& root, TimeMethod method, const SourceRef& method_where) {
  const Section s = r.section(root, "time");
  TimeControl t;
  t.method = method;
  t.method_where = method_where;
  t.end_time = r.real(s, "end");
  if (method == TimeMethod::implicit_static) {
    t.implicit = read_implicit(r, s);
    t.bulk_viscosity = 0.0;  // quasi-static: no inertia to damp
    t.checkpoint_every = r.real(s, "checkpoint_every");
    t.progress_interval = r.real(s, "progress_interval");
    return t;
  }
  const toml::node* target = r.node(s, "target_dt");
  t.auto_step = target && target->is_string();
  if (t.auto_step && target->value<std::string>() != "auto")
    r.fail(target, s.child("target_dt"),
           fmt::format("expected a number, a table {{ t = [...], value = [...] }} or \"auto\", got \"{}\"",
                       *target->value<std::string>()));
  if (!t.auto_step) t.target_dt = r.table(s, "target_dt");
  const std::vector<double>& steps = t.target_dt.y();
  if (!t.target_dt.is_constant() && *std::min_element(steps.begin(), steps.end()) <= 0.0)
    r.fail(r.node(s, "target_dt"), s.child("target_dt.value"),
           "a schedule needs every value > 0 (mass scaling cannot be switched off during a run)");
  t.fixed_dt = r.real(s, "fixed_dt");
  if (t.mass_scaling() && t.fixed_dt > 0.0)
    r.fail(r.node(s, "fixed_dt"), s.child("fixed_dt"),
           "give either target_dt (mass scaling) or fixed_dt (no mass scaling), not both");
  t.mass_scaling_interval = r.integer(s, "mass_scaling_interval");
  t.safety_factor = r.real(s, "safety_factor");
  t.thermal_subcycling = r.boolean(s, "thermal_subcycling");
  t.bulk_viscosity = r.real(s, "bulk_viscosity");
  t.energy_ratio_warning = r.real(s, "energy_ratio_warning");
  t.mold_reference_motion = r.choice(s, "reference_motion") == "mold";
  t.audit_window = r.integer(s, "audit_window");
  t.added_mass_limit = r.real(s, "added_mass_limit");
  t.audit_fails_run = r.choice(s, "audit") == "fail";
  t.checkpoint_every = r.real(s, "checkpoint_every");
  t.progress_interval = r.real(s, "progress_interval");
  return t;
}

ParallelConfig read_parallel(const TomlReader& r, const Section& root) {
  const Section s = r.section(root, "parallel");
  ParallelConfig p;
  p.solid_cell_weight = r.real(s, "solid_cell_weight");
  p.rebalance_interval = r.real(s, "rebalance_interval");
  return p;
}

/// `end_overridden`: time.end came from --set, so output times past it are dropped (with a note) rather than
/// refused: `--set time.end=3` alone makes a short run of any deck.
OutputConfig read_output(const TomlReader& r, const Section& root, double end_time, bool end_overridden,
                         std::vector<std::string>& notes) {
  const Section s = r.section(root, "output");
  OutputConfig o;
  o.interval = r.real(s, "interval");
  o.times = r.real_list(s, "times");
  std::string dropped;
  for (std::size_t i = 0; i < o.times.size(); ++i)
    if (o.times[i] > end_time) {
      if (!end_overridden)
        r.fail(&(*r.node(s, "times")->as_array())[i], fmt::format("{}[{}]", s.child("times"), i),
               fmt::format("is after time.end = {} s (got {} s)", end_time, o.times[i]));
      dropped += fmt::format("{}{}", dropped.empty() ? "" : ", ", o.times[i]);
    }
  if (!dropped.empty()) {
    std::erase_if(o.times, [end_time](double t) { return t > end_time; });
    notes.push_back(fmt::format("{}: output times after time.end = {} s dropped: {} s", r.where(r.node(s, "times")),
                                end_time, dropped));
  }
  o.fields = r.choice_list(s, "fields");
  for (const Section& p : r.section_array(s, "probe")) {
    ProbeConfig c;
    c.name = r.string(p, "name");
    c.where = r.ref(r.node(p, "name"), p.child("name"));
    for (const auto& other : o.probes)
      if (other.name == c.name)
        r.fail(r.node(p, "name"), p.child("name"), fmt::format("probe '{}' is already defined", c.name));
    c.start = r.point(p, "start");
    c.end = r.point(p, "end");
    if (c.start == c.end) r.fail(r.node(p, "end"), p.child("end"), "must differ from start");
    c.points = r.integer(p, "points");
    o.probes.push_back(std::move(c));
  }
  return o;
}

}  // namespace

Deck parse_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file) || !in)
    throw InputError(fmt::format("{}: cannot read the deck file", file.string()));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_deck_text(text, file, overrides);
}

Deck parse_deck_text(std::string_view text, const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const TomlReader r(file.string());
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  input_detail::apply_overrides(root, overrides, r);
  r.check_keys(root, "", "");
  const Section top{&root, &root, "", ""};
  SourceRef method_where;
  const TimeMethod method = read_method(r, top, method_where);
  if (method == TimeMethod::implicit_static)
    r.refuse_keys(root, "", "", KeyMethod::explicit_only,
                  "applies to time.method = \"explicit\" only (this deck sets time.method = \"implicit\")");
  else
    r.refuse_keys(root, "", "", KeyMethod::implicit_only,
                  "applies to time.method = \"implicit\" only (this deck runs the explicit method, the default)");

  Deck deck;
  deck.file = file;
  deck.sources = input_detail::map_sources(root, r);
  deck.mesh = read_mesh(r, top, file.parent_path());

  // Materials, in the (sorted) order of the TOML table.
  const Section mats = r.section(top, "material");
  if (!mats.table || mats.table->empty()) r.fail_missing(top, "material", "at least one [material.NAME]");
  std::vector<PendingMaterial> pending;
  for (const auto& [k, n] : *mats.table) {
    const Section s = r.section(mats, k.str());
    pending.emplace_back();
    deck.materials.push_back(read_material(r, s, std::string(k.str()), pending.back()));
  }

  const auto blocks = r.section_array(top, "block");
  if (!r.has(top, "block")) r.fail_missing(top, "block", "at least one [[block]]");
  if (blocks.empty()) r.fail(r.node(top, "block"), "block", "needs at least one [[block]]");
  for (const Section& s : blocks) {
    BlockConfig b = read_block(r, s, deck);
    for (const auto& other : deck.blocks)
      if (other.group == b.group)
        r.fail(r.node(s, "group"), s.child("group"),
               fmt::format("group '{}' already has a block ({})", b.group, other.where.str()));
    deck.blocks.push_back(std::move(b));
  }

  deck.initial.temperature = r.real(r.section(top, "initial"), "temperature");
  for (const Section& s : r.section_array(top, "thermal_bc")) deck.thermal_bcs.push_back(read_thermal_bc(r, s));
  for (const Section& s : r.section_array(top, "mechanical_bc"))
    deck.mechanical_bcs.push_back(read_mechanical_bc(r, s));
  for (const Section& s : r.section_array(top, "contact")) deck.contacts.push_back(read_contact(r, s));
  deck.time = read_time(r, top, method, method_where);
  const toml::node* end_node = r.node(r.section(top, "time"), "end");
  const bool end_overridden = end_node && end_node->source().path &&
                              end_node->source().path->starts_with(input_detail::override_source_prefix);
  deck.output = read_output(r, top, deck.time.end_time, end_overridden, deck.notes);
  deck.parallel = read_parallel(r, top);

  // The temperature range every generated table must cover: 0 to 2000 °C widened to every temperature the deck
  // names, with 100 °C to spare (tables are held constant outside their range), and never below absolute zero
  // (the resolved deck writes the tables out, and must parse back).
  double t_lo = std::min(0.0, deck.initial.temperature), t_hi = std::max(2000.0, deck.initial.temperature);
  const auto widen = [&](double t) { t_lo = std::min(t_lo, t), t_hi = std::max(t_hi, t); };
  for (const auto& bc : deck.thermal_bcs) {
    if (bc.kind == ThermalBcKind::temperature) widen(bc.value.min_value()), widen(bc.value.max_value());
    if (bc.kind == ThermalBcKind::convection) widen(bc.ambient);
  }
  for (std::size_t i = 0; i < deck.materials.size(); ++i) {
    widen(deck.materials[i].thermal.solidus), widen(deck.materials[i].thermal.liquidus);
    if (const auto& cp = pending[i].specific_heat) widen(cp->x().front()), widen(cp->x().back());
  }
  t_lo = std::max(t_lo - 100.0, input_detail::absolute_zero), t_hi += 100.0;
  for (std::size_t i = 0; i < deck.materials.size(); ++i) finish_material(deck.materials[i], pending[i], t_lo, t_hi);
  deck.warnings = check_deck_sanity(deck);
  return deck;
}

}  // namespace meniscus
