// SPDX-License-Identifier: MIT
// The molds' start positions against the strand (see mold_placement.hpp).
#include "meniscus/input/mold_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "meniscus/contact/mold_profile.hpp"
#include "meniscus/contact/mold_surface.hpp"
#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

std::array<double, 2> centroid(const Mesh& mesh) {
  std::array<double, 2> c{};
  const int n = mesh.num_nodes();
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) c[d] += mesh.coordinates[static_cast<std::size_t>(i) * 3 + d] / n;
  return c;
}

/// The mold at t = 0 (motion does not matter here), oriented towards the mesh centroid as in the run.
MoldSurface mold_at_start(const ContactConfig& c, const Mesh& mesh) {
  std::vector<std::array<double, 2>> v;
  for (const auto& p : c.mold) v.push_back({p[0], p[1]});
  return MoldSurface(std::move(v), Table1D(0.0), Table1D(0.0), 0.0, 0.0, {0.0, 0.0}, centroid(mesh));
}

/// gap(x, y) of a strand point to the mold at t = 0: the polyline, or a depth-dependent section at the meniscus
/// level (where every node meets the mold, at its local time in 3D).
template <class Fn>
void with_start_gap(const ContactConfig& c, const Mesh& mesh, Fn&& fn) {
  std::visit(
      [&](const auto& form) {
        using Form = std::decay_t<decltype(form)>;
        const double z = c.meniscus_level, v = c.casting_speed;
        if constexpr (std::is_same_v<Form, std::monostate>) {
          const MoldSurface mold = mold_at_start(c, mesh);
          fn([&](double x, double y) { return mold.closest(x, y).gap; });
        } else if constexpr (std::is_same_v<Form, ProfileMold>) {
          const double side = profile_side(form, centroid(mesh));
          fn([&](double x, double y) { return mold_point(form, x, y, 0.0, 0.0, z, v, side).gap; });
        } else {
          fn([&](double x, double y) { return mold_point(form, x, y, 0.0, 0.0, z, v).gap; });
        }
      },
      c.profile);
}

bool is_polyline(const ContactConfig& c) { return std::holds_alternative<std::monostate>(c.profile); }

std::string node_name(const Mesh& mesh, int node) {
  const double* x = &mesh.coordinates[static_cast<std::size_t>(node) * 3];
  return fmt::format("node {} at ({:.6g}, {:.6g}) m",
                     mesh.node_source_ids.empty() ? node : mesh.node_source_ids[node], x[0], x[1]);
}

}  // namespace

MoldPlacement mold_placement(const ContactConfig& c, const Mesh& mesh) {
  MoldPlacement p;
  const NodeSet* ns = mesh.find_node_set(c.group);
  if (!ns || (is_polyline(c) && c.mold.size() < 2)) return p;
  with_start_gap(c, mesh, [&](const auto& gap_at) {
    for (int node : ns->nodes) {
      const double* x = &mesh.coordinates[static_cast<std::size_t>(node) * 3];
      const double gap = gap_at(x[0], x[1]);
      ++p.nodes;
      p.nearest_gap = std::min(p.nearest_gap, gap);
      if (-gap > penetration_tolerance) ++p.penetrating;
      if (-gap > p.deepest) p.deepest = -gap, p.deepest_node = node;
    }
  });
  return p;
}

std::vector<std::array<double, 3>> offset_mold(const ContactConfig& c, const Mesh& mesh, double distance) {
  const MoldSurface mold = mold_at_start(c, mesh);
  const std::size_t nv = c.mold.size();
  // Unit normal of each segment towards the strand: the closest-point normal at its midpoint.
  std::vector<std::array<double, 2>> normal(nv - 1);
  for (std::size_t i = 0; i + 1 < nv; ++i)
    normal[i] = mold.closest(0.5 * (c.mold[i][0] + c.mold[i + 1][0]), 0.5 * (c.mold[i][1] + c.mold[i + 1][1])).normal;
  std::vector<std::array<double, 3>> out = c.mold;
  for (std::size_t j = 0; j < nv; ++j) {
    std::array<double, 2> shift;
    if (j == 0 || j + 1 == nv) {
      const auto& n = normal[j == 0 ? 0 : nv - 2];
      shift = {n[0], n[1]};
    } else {
      const auto& a = normal[j - 1];
      const auto& b = normal[j];
      const double w = 1.0 + a[0] * b[0] + a[1] * b[1];  // > 0 unless the polyline folds back on itself
      shift = w > 1e-12 ? std::array<double, 2>{(a[0] + b[0]) / w, (a[1] + b[1]) / w} : std::array<double, 2>{a[0], a[1]};
    }
    out[j][0] -= distance * shift[0];
    out[j][1] -= distance * shift[1];
  }
  return out;
}

std::vector<std::string> check_mold_placement(Deck& deck, const Mesh& mesh) {
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < deck.contacts.size(); ++k) {
    ContactConfig& c = deck.contacts[k];
    const SourceRef where = is_polyline(c) ? deck.sources.at(fmt::format("contact[{}].mold", k)) : c.profile_where;
    MoldPlacement p = mold_placement(c, mesh);
    if (p.penetrating > 0 && !is_polyline(c))
      throw InputError(fmt::format(
          "{}: the strand starts inside this mold: {} of the {} nodes of '{}' are behind it at the meniscus level "
          "Z = {:g} m, the deepest {:.4g} mm ({}); the mold section must start on or outside the strand surface",
          where.str(), p.penetrating, p.nodes, c.group, c.meniscus_level, 1e3 * p.deepest,
          node_name(mesh, p.deepest_node)));
    if (p.penetrating > 0) {
      if (!c.adjust)
        throw InputError(fmt::format(
            "{}: the strand starts inside this mold: {} of the {} nodes of '{}' are behind it, the deepest {:.4g} mm "
            "({}); move the mold out, or set contact[{}].adjust = true to offset it outward by that depth",
            where.str(), p.penetrating, p.nodes, c.group, 1e3 * p.deepest, node_name(mesh, p.deepest_node), k));
      const double moved = p.deepest;
      c.mold = offset_mold(c, mesh, moved);
      const MoldPlacement after = mold_placement(c, mesh);
      if (after.penetrating > 0)
        throw InputError(fmt::format(
            "{}: adjust = true could not move this mold clear of '{}': after an outward offset of {:.4g} mm, {} nodes "
            "are still behind it (the deepest {:.4g} mm, {}); correct the polyline",
            where.str(), c.group, 1e3 * moved, after.penetrating, 1e3 * after.deepest,
            node_name(mesh, after.deepest_node)));
      deck.notes.push_back(fmt::format(
          "{}: adjust = true moved this mold outward by {:.4g} mm: {} of the {} nodes of '{}' started behind it "
          "(the deepest {}); the nearest node now has a gap of {:.3g} mm",
          where.str(), 1e3 * moved, p.penetrating, p.nodes, c.group, node_name(mesh, p.deepest_node),
          1e3 * after.nearest_gap));
      p = after;
    }
    if (p.nodes > 0 && p.nearest_gap > far_mold_gap)
      warnings.push_back(fmt::format(
          "{}: the nearest node of '{}' is {:.4g} mm from this mold at the start (more than {:g} mm): an open gap "
          "that wide barely conducts; is the mold in mm (the deck is in m), or beside the wrong face?",
          where.str(), c.group, 1e3 * p.nearest_gap, 1e3 * far_mold_gap));
  }
  return warnings;
}

}  // namespace meniscus
