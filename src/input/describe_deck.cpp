// SPDX-License-Identifier: MIT
// describe_deck: the resolved deck as TOML, every default and generated table included (DIR/deck.resolved.toml).
//
// The echo is itself a valid deck (the generated enthalpy, liquid fraction and thermal strain tables appear as
// the explicit alternatives `enthalpy` and `thermal_strain`), so a run can be reproduced from its log; the
// round trip parse → describe → parse is tested. Numbers are printed in shortest round-trip form, so nothing
// is lost. Units come from the schema, as comments.
#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>
#include <variant>

#include "meniscus/input/deck_schema.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace meniscus {
namespace {

/// Shortest round-trip form; a negative zero as "-0.0" ("-0" would read back as the integer 0, losing the sign).
std::string num(double v) { return v == 0.0 && std::signbit(v) ? "-0.0" : fmt::format("{}", v); }

std::string str(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string bare_or_quoted(std::string_view key) {
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return str(key);
  return key.empty() ? str(key) : std::string(key);
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string table(const Table1D& t, std::string_view xname) {
  if (t.is_constant()) return num(t.y().front());
  return fmt::format("{{ {} = {}, value = {} }}", xname, list(t.x()), list(t.y()));
}

class Writer {
 public:
  void header(std::string_view h) { out_ += fmt::format("\n{}\n", h); }
  /// key = value   # unit (from the schema pattern)
  void line(std::string_view key, const std::string& value, std::string_view pattern) {
    const KeyDescriptor* d = find_key(pattern);
    line_with_unit(key, value, d ? d->unit : std::string_view{});
  }
  void line_with_unit(std::string_view key, const std::string& value, std::string_view unit) {
    std::string l = fmt::format("{} = {}", key, value);
    if (!unit.empty()) l = fmt::format("{:<40} # {}", l, unit);
    out_ += l + "\n";
  }
  void comment(std::string_view text) { out_ += fmt::format("# {}\n", text); }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

const char* name(Integration i) { return i == Integration::full ? "full" : "reduced"; }
const char* name(PlaneMode p) { return p == PlaneMode::plane_strain ? "plane_strain" : "generalized_plane_strain"; }
const char* name(ThermalBcKind k) {
  return k == ThermalBcKind::temperature ? "temperature" : k == ThermalBcKind::flux ? "flux" : "convection";
}
const char* name(MechanicalBcKind k) {
  switch (k) {
    case MechanicalBcKind::fixed: return "fixed";
    case MechanicalBcKind::displacement: return "displacement";
    case MechanicalBcKind::velocity: return "velocity";
    case MechanicalBcKind::tie: return "tie";
    case MechanicalBcKind::pressure: return "pressure";
    case MechanicalBcKind::symmetry: return "symmetry";
  }
  return "";
}

void write_material(Writer& w, const MaterialConfig& m) {
  const bool steel = m.model == MaterialModel::steel;
  w.header(fmt::format("[material.{}]", bare_or_quoted(m.name)));
  w.line("model", str(steel ? "steel" : "elastic_plastic"), "material.*.model");
  const auto tab = [&](std::string_view key, const Table1D& t) {
    if (!t.empty()) w.line(key, table(t, "T"), fmt::format("material.*.{}", key));
  };
  const ThermalProperties& th = m.thermal;
  w.line("density", num(th.density), "material.*.density");
  tab("conductivity", th.conductivity);
  w.line("latent_heat", num(th.latent_heat), "material.*.latent_heat");
  w.line("solidus", num(th.solidus), "material.*.solidus");
  w.line("liquidus", num(th.liquidus), "material.*.liquidus");
  tab("enthalpy", th.enthalpy);
  tab("liquid_fraction", th.liquid_fraction);
  tab("youngs_modulus", m.elastic.youngs_modulus);
  tab("poisson_ratio", m.elastic.poisson_ratio);
  tab("thermal_strain", m.elastic.thermal_strain);
  if (!steel) {
    tab("yield_stress", m.yield_stress);
    return;
  }
  w.line("carbon", num(m.steel.carbon), "material.*.carbon");
  w.line("manganese", num(m.steel.manganese), "material.*.manganese");
  w.line("silicon", num(m.steel.silicon), "material.*.silicon");
  w.line("phosphorus", num(m.steel.phosphorus), "material.*.phosphorus");
  w.line("sulfur", num(m.steel.sulfur), "material.*.sulfur");
  w.line("cooling_rate", num(m.steel.cooling_rate), "material.*.cooling_rate");
  w.line("liquid_yield_stress", num(m.steel.liquid_yield_stress), "material.*.liquid_yield_stress");
  w.line("ferrite_switch", num(m.steel.ferrite_switch), "material.*.ferrite_switch");
  tab("ferrite_fraction", m.steel.ferrite_fraction);
  if (m.steel.reference_temperature > -1e29)
    w.line("reference_temperature", num(m.steel.reference_temperature), "material.*.reference_temperature");
  else
    w.comment("reference_temperature: the solidus");
}

std::string point(const std::array<double, 3>& p) { return list({p[0], p[1], p[2]}); }

std::string points(const std::vector<std::array<double, 3>>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}[{}, {}]", i ? ", " : "", num(v[i][0]), num(v[i][1]));
  return s + "]";
}

void write_contact(Writer& w, const ContactConfig& c) {
  w.header("[[contact]]");
  w.line("group", str(c.group), "contact[].group");
  const bool polyline = std::holds_alternative<std::monostate>(c.profile);
  if (polyline) {
    w.line("mold", points(c.mold), "contact[].mold");
    if (c.adjust)
      w.comment("the mold above is the adjusted one (moved out to touch the strand); adjust = true found it");
    w.line("velocity_x", table(c.velocity_x, "t"), "contact[].velocity_x");
    w.line("velocity_y", table(c.velocity_y, "t"), "contact[].velocity_y");
    w.line("taper", num(c.taper), "contact[].taper");
    w.line("taper_center", point(c.taper_center), "contact[].taper_center");
  } else {
    w.line("meniscus_level", num(c.meniscus_level), "contact[].meniscus_level");
    if (c.local_time.active) w.line("leading_edge", num(c.local_time.leading_edge), "contact[].leading_edge");
  }
  w.line("casting_speed", num(c.casting_speed), "contact[].casting_speed");
  w.line("friction", num(c.friction), "contact[].friction");
  w.line("penalty_scale", num(c.penalty_scale), "contact[].penalty_scale");
  const char* heat = c.heat == ContactHeat::flux ? "flux" : c.heat == ContactHeat::coefficient ? "coefficient" : "gap";
  w.line("heat_transfer", str(heat), "contact[].heat_transfer");
  if (c.heat != ContactHeat::flux) w.line("mold_temperature", table(c.mold_temperature, "t"), "contact[].mold_temperature");
  if (c.heat == ContactHeat::flux) w.line("heat_flux", table(c.heat_flux, "t"), "contact[].heat_flux");
  if (c.heat == ContactHeat::coefficient)
    w.line("heat_transfer_coefficient", table(c.heat_transfer_coefficient, "t"), "contact[].heat_transfer_coefficient");
  if (c.heat == ContactHeat::gap_law) {
    w.line("critical_gap", num(c.critical_gap), "contact[].critical_gap");
    if (!c.gas_conductivity.empty())
      w.line("gas_conductivity", table(c.gas_conductivity, "T"), "contact[].gas_conductivity");
    else
      w.comment("gas_conductivity: air at 1 atm (the default)");
    if (c.contact_conductance > 0.0)
      w.line("h0", num(c.contact_conductance), "contact[].h0");
    else
      w.line("contact_resistance", num(c.contact_resistance), "contact[].contact_resistance");
    w.line("strand_emissivity", num(c.strand_emissivity), "contact[].strand_emissivity");
    w.line("mold_emissivity", num(c.mold_emissivity), "contact[].mold_emissivity");
  }
  // The section's sub-tables close the contact (a TOML table header ends the [[contact]] keys).
  std::visit(
      [&](const auto& form) {
        using Form = std::decay_t<decltype(form)>;
        if constexpr (std::is_same_v<Form, FunnelMold>) {
          w.header("[contact.funnel]");
          w.line("half_width", num(form.half_width), "contact[].funnel.half_width");
          w.line("narrow_face_thickness", num(form.narrow_face_thickness), "contact[].funnel.narrow_face_thickness");
          w.line("crown", num(form.crown), "contact[].funnel.crown");
          w.line("funnel_length", num(form.funnel_length), "contact[].funnel.funnel_length");
          w.line("inner_flat", num(form.inner_flat), "contact[].funnel.inner_flat");
          w.line("inflection", num(form.inflection), "contact[].funnel.inflection");
          w.line("outer_flat", num(form.outer_flat), "contact[].funnel.outer_flat");
          w.line("taper", num(form.taper), "contact[].funnel.taper");
        } else if constexpr (std::is_same_v<Form, RectangleMold>) {
          w.header("[contact.rectangle]");
          w.line("half_width_x", num(form.half_width_x), "contact[].rectangle.half_width_x");
          w.line("half_width_y", num(form.half_width_y), "contact[].rectangle.half_width_y");
          w.line("corner_radius", num(form.corner_radius), "contact[].rectangle.corner_radius");
          w.line("taper", num(form.taper), "contact[].rectangle.taper");
        } else if constexpr (std::is_same_v<Form, ProfileMold>) {
          for (std::size_t k = 0; k < form.depths.size(); ++k) {
            w.header("[[contact.profile]]");
            w.line("depth", num(form.depths[k]), "contact[].profile[].depth");
            std::vector<std::array<double, 3>> p;
            for (const auto& q : form.points[k]) p.push_back({q[0], q[1], 0.0});
            w.line("points", points(p), "contact[].profile[].points");
          }
        }
      },
      c.profile);
}

}  // namespace

std::string describe_deck(const Deck& deck, const std::filesystem::path& written_to) {
  Writer w;
  w.comment(fmt::format("Resolved deck {} (every default and generated table included)", deck.file.string()));

  w.header("[mesh]");
  // A relative mesh path is relative to the folder the text is written to (the deck's rule).
  std::filesystem::path mesh_file = deck.mesh.file;
  if (!written_to.empty())
    mesh_file = std::filesystem::absolute(mesh_file).lexically_normal().lexically_relative(
        std::filesystem::absolute(written_to).lexically_normal());
  w.line("file", str(mesh_file.string()), "mesh.file");
  w.line("scale", num(deck.mesh.scale), "mesh.scale");
  if (!deck.mesh.parameters.empty()) {
    std::string p = "{ ";
    for (std::size_t i = 0; i < deck.mesh.parameters.size(); ++i)
      p += fmt::format("{}{} = {}", i ? ", " : "", bare_or_quoted(deck.mesh.parameters[i].first),
                       num(deck.mesh.parameters[i].second));
    w.line("parameters", p + " }", "mesh.parameters");
  }

  for (const auto& m : deck.materials) write_material(w, m);

  for (const auto& b : deck.blocks) {
    w.header("[[block]]");
    w.line("group", str(b.group), "block[].group");
    w.line("material", str(b.material), "block[].material");
    w.line("integration", str(name(b.integration)), "block[].integration");
    if (b.plane_given)
      w.line("plane", str(name(b.plane)), "block[].plane");
    else
      w.comment(fmt::format("plane = {} (default, 2D meshes only)", str(name(b.plane))));
    w.line("hourglass_stiffness", num(b.hourglass_stiffness), "block[].hourglass_stiffness");
    w.line("skip_liquid", b.skip_liquid ? "true" : "false", "block[].skip_liquid");
  }

  w.header("[initial]");
  w.line("temperature", num(deck.initial.temperature), "initial.temperature");

  for (const auto& bc : deck.thermal_bcs) {
    w.header("[[thermal_bc]]");
    w.line("group", str(bc.group), "thermal_bc[].group");
    w.line("type", str(name(bc.kind)), "thermal_bc[].type");
    if (bc.kind == ThermalBcKind::convection) {
      w.line("h", table(bc.h, "T"), "thermal_bc[].h");
      w.line("ambient", num(bc.ambient), "thermal_bc[].ambient");
    } else {
      w.line_with_unit("value", table(bc.value, "t"),
                       bc.kind == ThermalBcKind::temperature ? "°C vs s" : "W/m² into the body vs s");
    }
  }
  for (const auto& bc : deck.mechanical_bcs) {
    w.header("[[mechanical_bc]]");
    w.line("group", str(bc.group), "mechanical_bc[].group");
    w.line("type", str(name(bc.kind)), "mechanical_bc[].type");
    if (bc.kind == MechanicalBcKind::symmetry) {
      w.line("normal", fmt::format("[{}, {}, {}]", num(bc.normal[0]), num(bc.normal[1]), num(bc.normal[2])),
             "mechanical_bc[].normal");
      continue;
    }
    if (bc.kind != MechanicalBcKind::pressure) {
      std::string c = "[";
      for (int i = 0; i < 3; ++i)
        if (bc.components[static_cast<std::size_t>(i)])
          c += fmt::format("{}\"{}\"", c.size() > 1 ? ", " : "", "xyz"[i]);
      w.line("components", c + "]", "mechanical_bc[].components");
    }
    if (bc.kind != MechanicalBcKind::fixed && bc.kind != MechanicalBcKind::tie)
      w.line_with_unit("value", table(bc.value, "t"),
                       bc.kind == MechanicalBcKind::displacement ? "m vs s"
                       : bc.kind == MechanicalBcKind::velocity   ? "m/s vs s"
                                                                 : "Pa vs s");
    if (bc.local_time.active) {
      w.line("casting_speed", num(bc.local_time.casting_speed), "mechanical_bc[].casting_speed");
      w.line("leading_edge", num(bc.local_time.leading_edge), "mechanical_bc[].leading_edge");
    }
  }

  for (const auto& c : deck.contacts) write_contact(w, c);

  const TimeControl& t = deck.time;
  w.header("[time]");
  w.line("end", num(t.end_time), "time.end");
  if (t.method == TimeMethod::implicit_static) {
    const ImplicitControl& c = t.implicit;
    w.line("method", str("implicit"), "time.method");
    w.line("initial_dt", num(c.initial_dt), "time.initial_dt");
    w.line("min_dt", num(c.min_dt), "time.min_dt");
    w.line("max_dt", num(c.max_dt), "time.max_dt");
    w.line("growth", num(c.growth), "time.growth");
    w.line("cutback", num(c.cutback), "time.cutback");
    w.line("easy_iterations", fmt::format("{}", c.easy_iterations), "time.easy_iterations");
    w.line("max_iterations", fmt::format("{}", c.max_iterations), "time.max_iterations");
    w.line("tolerance", num(c.tolerance), "time.tolerance");
    w.line("stabilization", num(c.stabilization), "time.stabilization");
    w.line("coupling", str(c.coupling == Coupling::iterated ? "iterated" : "staggered"), "time.coupling");
    w.line("coupling_tolerance", num(c.coupling_tolerance), "time.coupling_tolerance");
    w.line("checkpoint_every", num(t.checkpoint_every), "time.checkpoint_every");
    w.line("progress_interval", num(t.progress_interval), "time.progress_interval");
  } else {
  w.line("method", str("explicit"), "time.method");
  w.line_with_unit("target_dt",
                   t.auto_step                  ? std::string("\"auto\"")
                   : t.target_dt.is_constant() ? num(t.target_dt(0.0))
                                               : table(t.target_dt, "t"),
                   t.auto_step ? "s, mass scaling on, step chosen by the audit"
                   : t.mass_scaling() ? "s, mass scaling on" : "s, mass scaling off");
  w.line("fixed_dt", num(t.fixed_dt), "time.fixed_dt");
  w.line("mass_scaling_interval", fmt::format("{}", t.mass_scaling_interval), "time.mass_scaling_interval");
  w.line("safety_factor", num(t.safety_factor), "time.safety_factor");
  w.line("thermal_subcycling", t.thermal_subcycling ? "true" : "false", "time.thermal_subcycling");
  w.line("bulk_viscosity", num(t.bulk_viscosity), "time.bulk_viscosity");
  w.line("energy_ratio_warning", num(t.energy_ratio_warning), "time.energy_ratio_warning");
  w.line("reference_motion", str(t.mold_reference_motion ? "mold" : "rest"), "time.reference_motion");
  w.line("audit_window", fmt::format("{}", t.audit_window), "time.audit_window");
  w.line("added_mass_limit", num(t.added_mass_limit), "time.added_mass_limit");
  w.line("audit", t.audit_fails_run ? "\"fail\"" : "\"warn\"", "time.audit");
  w.line("checkpoint_every", num(t.checkpoint_every), "time.checkpoint_every");
  w.line("progress_interval", num(t.progress_interval), "time.progress_interval");
  }

  const OutputConfig& o = deck.output;
  w.header("[output]");
  w.line("interval", num(o.interval), "output.interval");
  w.line("times", list(o.times), "output.times");
  std::string f = "[";
  for (std::size_t i = 0; i < o.fields.size(); ++i) f += (i ? ", " : "") + str(o.fields[i]);
  w.line("fields", f + "]", "output.fields");
  for (const auto& p : o.probes) {
    w.header("[[output.probe]]");
    w.line("name", str(p.name), "output.probe[].name");
    w.line("start", list({p.start[0], p.start[1], p.start[2]}), "output.probe[].start");
    w.line("end", list({p.end[0], p.end[1], p.end[2]}), "output.probe[].end");
    w.line("points", fmt::format("{}", p.points), "output.probe[].points");
  }
  if (t.method == TimeMethod::implicit_static) return w.take();  // one rank: [parallel] is explicit only
  w.header("[parallel]");
  w.line("solid_cell_weight", num(deck.parallel.solid_cell_weight), "parallel.solid_cell_weight");
  w.line("rebalance_interval", num(deck.parallel.rebalance_interval), "parallel.rebalance_interval");
  return w.take();
}

}  // namespace meniscus
