// SPDX-License-Identifier: MIT
#include "meniscus/contact/mold_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "meniscus/contact/implicit_contact.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/model/stable_step.hpp"

namespace meniscus {
namespace {

/// Block index and local cell of a global cell index.
std::pair<int, int> locate_cell(const Model& m, int global) {
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const Block& blk = m.blocks[b];
    if (global >= blk.first_cell && global < blk.first_cell + blk.num_cells())
      return {static_cast<int>(b), global - blk.first_cell};
  }
  return {-1, -1};
}

/// Area of a facet in the reference configuration: length (2D, per unit thickness) or quad area (3D).
double facet_area(const Mesh& mesh, const std::int32_t* fn) {
  auto X = [&](int node, int d) { return node3(mesh.coordinates, node)[d]; };
  if (mesh.dim() == 2) return std::hypot(X(fn[1], 0) - X(fn[0], 0), X(fn[1], 1) - X(fn[0], 1));
  // Half the cross product of the diagonals: exact for a planar quad.
  double p[3], q[3];
  for (int d = 0; d < 3; ++d) p[d] = X(fn[2], d) - X(fn[0], d), q[d] = X(fn[3], d) - X(fn[1], d);
  const double c[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

}  // namespace

MoldContact::MoldContact(const ContactConfig& c, const Mesh& mesh, const Model& model, CornerSum sum)
    : mold_temperature_(c.mold_temperature), heat_mode_(c.heat), heat_flux_(c.heat_flux),
      heat_coefficient_(c.heat_transfer_coefficient), friction_(c.friction), penalty_scale_(c.penalty_scale),
      damping_(c.damping), damping_clearance_(c.damping_clearance), dim_(mesh.dim()), sum_(std::move(sum)) {
  const FacetSet* fs = mesh.find_facet_set(c.group);
  if (!fs) throw InputError(c.where.str() + ": no facet set '" + c.group + "' in the mesh for the contact");
  if (c.mold.size() < 2)
    throw InputError(c.where.str() + ": the mold polyline needs at least two points (contact.mold)");
  conductance_.critical_gap = c.critical_gap;
  conductance_.gas_conductivity = c.gas_conductivity.empty() ? air_conductivity_table() : c.gas_conductivity;
  conductance_.contact_resistance = c.contact_resistance;
  conductance_.strand_emissivity = c.strand_emissivity;
  conductance_.mold_emissivity = c.mold_emissivity;

  // The strand side of the mold: the centroid of the mesh nodes lies inside the mold cavity.
  std::array<double, 2> centroid{};
  for (int i = 0; i < model.num_nodes; ++i)
    for (int d = 0; d < 2; ++d) centroid[d] += node3(model.x, i)[d] / model.num_nodes;
  std::vector<std::array<double, 2>> vertices;
  for (const auto& p : c.mold) vertices.push_back({p[0], p[1]});
  mold_ = MoldSurface(std::move(vertices), c.velocity_x, c.velocity_y, c.taper, c.casting_speed,
                      {c.taper_center[0], c.taper_center[1]}, centroid);

  const int nf = nodes_per_facet(mesh.kind), npe = model.nodes_per_cell();
  corner_scratch_.assign(static_cast<std::size_t>(model.num_cells) * npe, 0.0);
  nodal_scratch_.assign(model.num_nodes, 0.0);
  std::vector<double>& area = nodal_scratch_;  // ∫ N_a dA per local node, over every rank's facets
  for (std::size_t f = 0; f * nf < fs->facets_to_nodes.size(); ++f) {
    const std::int32_t* fn = &fs->facets_to_nodes[f * nf];
    const double A = facet_area(mesh, fn);
    const auto [b, cell] = locate_cell(model, fs->facets_to_cells[f]);
    if (b < 0) throw InputError(c.where.str() + ": facet of '" + c.group + "' bounds no cell of the model");
    const double depth = model.blocks[b].geometry.volume[cell] / A;
    const std::int32_t* cn = model.blocks[b].nodes_of(cell);
    for (int a = 0; a < nf; ++a) {
      const int k = static_cast<int>(std::find(cn, cn + npe, fn[a]) - cn);
      facet_terms_.push_back({fn[a], b, cell, fs->facets_to_cells[f] * npe + k, A / nf / depth});
      corner_scratch_[facet_terms_.back().corner] += A / nf;  // two facets of a corner cell share a slot
    }
  }
  sum_corners(model, area);
  // The contact nodes of this rank: the surface nodes it owns, in increasing local (= global) order.
  for (int i = 0; i < model.num_nodes; ++i)
    if (area[i] > 0.0 && (model.node_owned.empty() || model.node_owned[i])) {
      nodes_.push_back(i);
      area_.push_back(area[i]);
    }
  const std::size_t n = nodes_.size();
  stiffness_.assign(n, 0.0);
  gap_.assign(n, unlimited);
  pressure_.assign(n, 0.0);
  friction_force_.assign(n * 3, 0.0);
  gap_trial_.assign(n, unlimited);
  pressure_trial_.assign(n, 0.0);
  friction_trial_.assign(n * 3, 0.0);
  mold_.set_time(0.0);
  update_stiffness(model);
  // Initial gaps, so that add_heat before the first add_forces sees the real interface.
  for (std::size_t i = 0; i < n; ++i) {
    const double* X = node3(model.x, nodes_[i]);
    const double* u = node3(model.u, nodes_[i]);
    gap_[i] = mold_.closest(X[0], X[1], u[0], u[1]).gap;
  }
}

void MoldContact::sum_corners(const Model& m, std::vector<double>& nodal) {
  std::fill(nodal.begin(), nodal.end(), 0.0);
  if (sum_)
    sum_(corner_scratch_.data(), 1, nodal.data(), 1);
  else
    add_corners(m.node_corners, corner_scratch_.data(), 1, nodal.data(), 1);
}

void MoldContact::update_stiffness(const Model& m) {
  std::vector<double>& k = nodal_scratch_;
  std::fill(corner_scratch_.begin(), corner_scratch_.end(), 0.0);
  for (const Facet& t : facet_terms_) {
    const Block& b = m.blocks[t.block];
    if (b.lame_lambda.empty()) continue;
    corner_scratch_[t.corner] += penalty_scale_ * (b.lame_lambda[t.cell] + 2.0 * b.lame_mu[t.cell]) * t.area_over_depth;
  }
  sum_corners(m, k);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (k[nodes_[i]] > 0.0) stiffness_[i] = k[nodes_[i]];
}

void MoldContact::add_penalty_masses(Model& m, double target_dt, double f) {
  update_stiffness(m);
  const double s = target_dt / (2.0 * f);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    m.mass[nodes_[i]] += stiffness_[i] * s * s;
  }
}

void MoldContact::restart_at(double t) {
  mold_.set_time(t);
  std::fill(friction_force_.begin(), friction_force_.end(), 0.0);
}

void MoldContact::save_node_state(std::vector<double>& rows) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    rows.insert(rows.end(), {stiffness_[i], gap_[i], pressure_[i], friction_force_[i * 3], friction_force_[i * 3 + 1],
                             friction_force_[i * 3 + 2]});
}

void MoldContact::load_node_state(const std::vector<double>& rows) {
  if (rows.size() != nodes_.size() * node_state_width)
    throw InputError("contact restart state holds " + std::to_string(rows.size() / node_state_width) +
                     " nodes, the contact has " + std::to_string(nodes_.size()));
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double* r = &rows[i * node_state_width];
    stiffness_[i] = r[0], gap_[i] = r[1], pressure_[i] = r[2];
    for (int d = 0; d < 3; ++d) friction_force_[i * 3 + d] = r[3 + d];
  }
}

void MoldContact::save(std::vector<char>& out) const {
  std::vector<double> v{mold_.time(), mold_.translation()[0], mold_.translation()[1], sums_.friction_work,
                        static_cast<double>(nodes_.size())};
  save_node_state(v);
  const char* p = reinterpret_cast<const char*>(v.data());
  out.insert(out.end(), p, p + v.size() * sizeof(double));
}

void MoldContact::load(const std::vector<char>& in, std::size_t& offset) {
  auto read = [&](std::size_t count) {
    if (offset + count * sizeof(double) > in.size()) throw InputError("contact restart state is truncated");
    std::vector<double> v(count);
    std::memcpy(v.data(), in.data() + offset, count * sizeof(double));
    offset += count * sizeof(double);
    return v;
  };
  const std::vector<double> head = read(5);
  if (static_cast<std::size_t>(head[4]) != nodes_.size())
    throw InputError("contact restart state holds " + std::to_string(static_cast<long>(head[4])) +
                     " nodes, the contact has " + std::to_string(nodes_.size()));
  load_node_state(read(nodes_.size() * node_state_width));
  mold_.restore(head[0], {head[1], head[2]});
  sums_ = ContactSums{};
  sums_.friction_work = head[3];
}

void MoldContact::restore_mold(const std::array<double, 3>& state, double friction_work) {
  mold_.restore(state[0], {state[1], state[2]});
  sums_ = ContactSums{};
  sums_.friction_work = friction_work;
}

double MoldContact::stable_step(const Model& m) const {
  double dt = unlimited;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (stiffness_[i] > 0.0) dt = std::min(dt, 2.0 * std::sqrt(m.mass[nodes_[i]] / stiffness_[i]));
  return dt;
}

void MoldContact::add_forces(const Model& m, double t, double dt, std::vector<double>& f) {
  if (t > mold_.time()) mold_.advance(mold_.time(), t - mold_.time());
  ContactSums s;
  s.friction_work = sums_.friction_work;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double* X = node3(m.x, nodes_[i]);
    const double* u = node3(m.u, nodes_[i]);
    const double* v = node3(m.v, nodes_[i]);
    double* fa = node3(f, nodes_[i]);
    const MoldPoint p = mold_.closest(X[0], X[1], u[0], u[1]);
    gap_[i] = p.gap;
    double* ft = &friction_force_[i * 3];
    if (p.gap >= 0.0) {
      pressure_[i] = 0.0;
      ft[0] = ft[1] = ft[2] = 0.0;
      continue;
    }
    const double kp = stiffness_[i];
    const double fn = -kp * p.gap;
    const double n[3] = {p.normal[0], p.normal[1], 0.0};
    // Relative tangential velocity of the node over the mold (v at n+½).
    double vr[3] = {v[0] - p.velocity[0], v[1] - p.velocity[1], dim_ == 3 ? v[2] : 0.0};
    const double vn = vr[0] * n[0] + vr[1] * n[1];
    for (int d = 0; d < 3; ++d) vr[d] -= vn * n[d];
    // Old tangential force rotated into the current tangent plane, then the elastic-slip predictor.
    const double ftn = ft[0] * n[0] + ft[1] * n[1];
    double trial[3];
    for (int d = 0; d < 3; ++d) trial[d] = ft[d] - ftn * n[d] - kp * dt * vr[d];
    const double mag = std::sqrt(trial[0] * trial[0] + trial[1] * trial[1] + trial[2] * trial[2]);
    const double limit = friction_ * fn;
    if (mag > limit) {
      const double r = limit / mag;
      for (int d = 0; d < 3; ++d) trial[d] *= r;
      const double vt = std::sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]);
      s.friction_work += limit * vt * dt;
    }
    for (int d = 0; d < 3; ++d) {
      ft[d] = trial[d];
      fa[d] += fn * n[d] + trial[d];
      s.normal_force[d] += fn * n[d];
      s.friction_force[d] += trial[d];
    }
    pressure_[i] = fn / area_[i];
    s.penalty_energy += 0.5 * kp * p.gap * p.gap;
    s.max_penetration = std::max(s.max_penetration, -p.gap);
    ++s.nodes_in_contact;
  }
  sums_ = s;
}

double MoldContact::conductance_at(std::size_t i, double ts, double tm, double t) const {
  return heat_mode_ == ContactHeat::coefficient ? heat_coefficient_(t) : conductance_(gap_[i], ts, tm);
}

double MoldContact::add_heat(const Model& m, double t, std::vector<double>& heat) const {
  // The heat mode is chosen once per call, not per node.
  double total = 0.0;
  switch (heat_mode_) {
    case ContactHeat::flux: {
      const double q_out = heat_flux_(t);
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const double q = -q_out * area_[i];
        heat[nodes_[i]] += q;
        total += q;
      }
      break;
    }
    case ContactHeat::coefficient: {
      const double tm = mold_temperature_(t), h = heat_coefficient_(t);
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const double q = h * (tm - m.T[nodes_[i]]) * area_[i];
        heat[nodes_[i]] += q;
        total += q;
      }
      break;
    }
    case ContactHeat::gap_law: {
      const double tm = mold_temperature_(t);
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const int node = nodes_[i];
        const double ts = m.T[node];
        const double q = conductance_(gap_[i], ts, tm) * (tm - ts) * area_[i];
        heat[node] += q;
        total += q;
      }
      break;
    }
  }
  return total;
}

void MoldContact::add_implicit_forces(const Model& m, std::span<const double> u, double dt, std::span<double> f,
                                      std::span<double> tangent) {
  ContactSums s;
  s.friction_work = sums_.friction_work;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const std::size_t node = static_cast<std::size_t>(nodes_[i]);
    const double* X = node3(m.x, nodes_[i]);
    const double* un = node3(m.u, nodes_[i]);
    const double* ui = u.data() + node * 3;
    const MoldPoint p = mold_.closest(X[0], X[1], ui[0], ui[1]);
    ContactPointInput in;
    in.gap = p.gap;
    in.normal = {p.normal[0], p.normal[1], 0.0};
    in.curvature = p.curvature;
    in.gap_start = gap_[i];
    in.slip = {ui[0] - un[0] - dt * p.velocity[0], ui[1] - un[1] - dt * p.velocity[1], dim_ == 3 ? ui[2] - un[2] : 0.0};
    in.friction_start = {friction_force_[i * 3], friction_force_[i * 3 + 1], friction_force_[i * 3 + 2]};
    in.stiffness = stiffness_[i];
    in.friction = friction_;
    in.damping = damping_;
    in.clearance = damping_clearance_;
    in.dt = dt;
    const ContactPointResponse r = implicit_contact_point(in);
    for (int d = 0; d < 3; ++d) {
      f[node * 3 + d] += r.force[d];
      friction_trial_[i * 3 + d] = r.friction[d];
    }
    std::copy(r.tangent.begin(), r.tangent.end(), tangent.begin() + static_cast<std::ptrdiff_t>(i) * 9);
    gap_trial_[i] = p.gap;
    pressure_trial_[i] = r.normal_force / area_[i];
    if (!r.in_contact) continue;
    for (int d = 0; d < 3; ++d) {
      s.normal_force[d] += r.normal_force * in.normal[d];
      s.friction_force[d] += r.friction[d];
    }
    s.friction_work += r.slip_work;
    s.penalty_energy += 0.5 * stiffness_[i] * p.gap * p.gap;
    s.max_penetration = std::max(s.max_penetration, -p.gap);
    ++s.nodes_in_contact;
  }
  sums_trial_ = s;
}

void MoldContact::commit_implicit() {
  gap_.swap(gap_trial_);
  pressure_.swap(pressure_trial_);
  friction_force_.swap(friction_trial_);
  std::copy(gap_.begin(), gap_.end(), gap_trial_.begin());  // the trial starts as the state
  sums_ = sums_trial_;
}

void MoldContact::add_implicit_heat(const Model& m, double t, std::span<double> heat, std::span<double> slope,
                                    bool trial_gaps) const {
  // As add_heat, the mode chosen once per call; slope is −∂Q_a/∂T_a, the heat Newton's diagonal.
  switch (heat_mode_) {
    case ContactHeat::flux: {
      const double q_out = heat_flux_(t);
      for (std::size_t i = 0; i < nodes_.size(); ++i) heat[nodes_[i]] -= q_out * area_[i];
      return;
    }
    case ContactHeat::coefficient: {
      const double tm = mold_temperature_(t), h = heat_coefficient_(t);
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const int node = nodes_[i];
        heat[node] += h * (tm - m.T[node]) * area_[i];
        slope[node] += h * area_[i];
      }
      return;
    }
    case ContactHeat::gap_law: break;
  }
  const double tm = mold_temperature_(t);
  const std::vector<double>& gaps = trial_gaps ? gap_trial_ : gap_;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int node = nodes_[i];
    const double ts = m.T[node];
    const double h = conductance_(gaps[i], ts, tm);
    heat[node] += h * (tm - ts) * area_[i];
    slope[node] += area_[i] * (h - conductance_.strand_slope(gaps[i], ts, tm) * (tm - ts));
  }
}

void MoldContact::surface_heat(const Model& m, double t, std::vector<double>& flux,
                               std::vector<double>& conductance) const {
  flux.assign(nodes_.size(), 0.0);
  conductance.assign(nodes_.size(), 0.0);
  const double tm = heat_mode_ == ContactHeat::flux ? 0.0 : mold_temperature_(t);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double ts = m.T[nodes_[i]];
    if (heat_mode_ == ContactHeat::flux) {
      flux[i] = heat_flux_(t);
      conductance[i] = 0.0;  // no mold temperature: a prescribed flux has no conductance
      continue;
    }
    conductance[i] = conductance_at(i, ts, tm, t);
    flux[i] = conductance[i] * (ts - tm);
  }
}

std::vector<MoldContact> make_mold_contacts(const std::vector<ContactConfig>& contacts, const Mesh& mesh,
                                            const Model& model, const CornerSum& sum) {
  std::vector<MoldContact> out;
  out.reserve(contacts.size());
  for (const ContactConfig& c : contacts) out.emplace_back(c, mesh, model, sum);
  return out;
}

}  // namespace meniscus
