// SPDX-License-Identifier: MIT
#include "meniscus/implicit/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "meniscus/mechanics/external_loads.hpp"

namespace meniscus {
namespace {

int find_root(std::vector<std::int32_t>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[parent[i]];
  return i;
}

/// The local basis of a node on skew planes: the normals q, then the node's constrained axes, then Gram–Schmidt
/// of the coordinate axes for the in-plane directions. Returns the number of prescribed rows (q's and axes).
int skew_basis(const Model& m, const SkewConstraint& c, std::array<double, 9>& R) {
  std::vector<std::array<double, 3>> rows;
  for (int k = 0; k < c.count; ++k) rows.push_back(c.q[k]);
  for (int a = 0; a < m.dim; ++a)
    if (m.dof_constrained[static_cast<std::size_t>(c.node) * 3 + a]) {
      std::array<double, 3> e{};
      e[a] = 1.0;
      rows.push_back(e);
    }
  const int prescribed = static_cast<int>(rows.size());
  for (int a = 0; a < m.dim && static_cast<int>(rows.size()) < m.dim; ++a) {
    std::array<double, 3> e{};
    e[a] = 1.0;
    for (const auto& q : rows) {
      const double p = e[0] * q[0] + e[1] * q[1] + e[2] * q[2];
      for (int d = 0; d < 3; ++d) e[d] -= p * q[d];
    }
    const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if (len < 1e-6) continue;
    for (double& v : e) v /= len;
    rows.push_back(e);
  }
  R.fill(0.0);
  for (int i = 0; i < m.dim; ++i)
    for (int j = 0; j < 3; ++j) R[static_cast<std::size_t>(i * 3 + j)] = rows[static_cast<std::size_t>(i)][j];
  if (m.dim == 2) R[8] = 1.0;
  return prescribed;
}

}  // namespace

EquilibriumSystem make_equilibrium_system(const Model& m, std::span<const MoldContact> contacts,
                                          double stabilization) {
  EquilibriumSystem s;
  s.stabilization = stabilization;
  s.dofs = mechanics_dofs(m);
  MechanicsDofs& d = s.dofs;
  const int dim = m.dim, n = d.size();
  s.prescribed.assign(static_cast<std::size_t>(n), 0);
  // (i) ties: every free tie's nodes share the equation of their representative (union-find, so that ties
  // sharing a node merge); a tie that follows a condition prescribes each of its nodes instead
  std::vector<std::int32_t> parent(static_cast<std::size_t>(m.num_nodes) * dim);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Tie& t : m.ties)
    for (int node : t.nodes) {
      const int a = find_root(parent, t.nodes.front() * dim + t.component), b = find_root(parent, node * dim + t.component);
      if (t.constrained)
        s.prescribed[static_cast<std::size_t>(node * dim + t.component)] = 1;
      else if (a != b)
        parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  d.equation.resize(parent.size());
  for (std::size_t i = 0; i < parent.size(); ++i) d.equation[i] = find_root(parent, static_cast<int>(i));
  // (ii) kinematic conditions on the global axes
  for (int node = 0; node < m.num_nodes; ++node)
    for (int c = 0; c < dim; ++c)
      if (m.dof_constrained[static_cast<std::size_t>(node) * 3 + c]) s.prescribed[static_cast<std::size_t>(d.dof(node, c))] = 1;
  // (iii) skew mirror planes: a local basis per node; its first rows (normals, constrained axes) are prescribed
  if (!m.skew_constraints.empty()) {
    d.rotation.assign(static_cast<std::size_t>(m.num_nodes), -1);
    for (const SkewConstraint& c : m.skew_constraints) {
      std::array<double, 9> R{};
      const int rows = skew_basis(m, c, R);
      for (int i = 0; i < dim; ++i) s.prescribed[static_cast<std::size_t>(d.dof(c.node, i))] = i < rows ? 1 : 0;
      d.rotation[static_cast<std::size_t>(c.node)] = static_cast<std::int32_t>(d.rotations.size());
      d.rotations.push_back(R);
    }
  }
  s.K = mechanics_matrix(m, d);
  s.fixed = s.prescribed;
  s.u.assign(static_cast<std::size_t>(m.num_nodes) * 3, 0.0);
  s.magnitude.assign(static_cast<std::size_t>(n), 0.0);
  s.diagonal.assign(static_cast<std::size_t>(n), 0.0);
  s.x_start.assign(static_cast<std::size_t>(n), 0.0);
  s.spring.assign(static_cast<std::size_t>(n), 0.0);
  std::size_t contact_nodes = 0;
  for (const MoldContact& c : contacts) {
    contact_nodes += c.nodes().size();
    s.symmetric = s.symmetric && !c.has_friction();
  }
  s.contact_tangent.assign(contact_nodes * 9, 0.0);
  return s;
}

void start_equilibrium_step(const Model& m, EquilibriumSystem& s) {
  predict_equilibrium(m, s, 0.0, s.x_start);
  s.springs_set = false;
}

void predict_equilibrium(const Model& m, const EquilibriumSystem& s, double dt, std::span<double> x) {
  const MechanicsDofs& d = s.dofs;
  std::fill(x.begin(), x.end(), 0.0);
  for (int node = 0; node < m.num_nodes; ++node) {
    double w[3];
    for (int c = 0; c < 3; ++c) w[c] = node3(m.u, node)[c] + dt * node3(m.v, node)[c];
    const double* R = d.rotation_of(node);
    for (int i = 0; i < m.dim; ++i) {
      double v = w[i];
      if (R) {
        v = 0.0;
        for (int j = 0; j < 3; ++j) v += R[i * 3 + j] * w[j];
      }
      const int e = d.dof(node, i);
      if (e == node * m.dim + i) x[static_cast<std::size_t>(e)] = v;  // a tie's value is its first node's
    }
  }
  // The mirror conditions hold exactly, not to the round-off of R (u^n + Δt v).
  for (const SkewConstraint& c : m.skew_constraints)
    for (int k = 0; k < c.count; ++k) x[static_cast<std::size_t>(d.dof(c.node, k))] = 0.0;
  if (d.gps) x[static_cast<std::size_t>(d.ez())] = m.out_of_plane.strain + dt * m.out_of_plane.rate;
}

void expand_displacements(const EquilibriumSystem& s, std::span<const double> x, std::span<double> u) {
  const MechanicsDofs& d = s.dofs;
  const int dim = d.dim;
  for (int node = 0; node < d.nodes; ++node) {
    double* un = u.data() + static_cast<std::size_t>(node) * 3;
    const double* R = d.rotation_of(node);
    if (!R) {
      for (int c = 0; c < dim; ++c) un[c] = x[static_cast<std::size_t>(d.dof(node, c))];
      if (dim == 2) un[2] = 0.0;
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      double v = 0.0;
      for (int i = 0; i < dim; ++i) v += R[i * 3 + j] * x[static_cast<std::size_t>(d.dof(node, i))];
      un[j] = j < dim ? v : 0.0;
    }
  }
}

EquilibriumAssembly assemble_equilibrium(Model& m, std::span<MoldContact> contacts, EquilibriumSystem& s,
                                         std::span<const double> x, double t_new, double dt, std::span<double> r,
                                         bool tangent) {
  const MechanicsDofs& d = s.dofs;
  const int dim = m.dim;
  EquilibriumAssembly out;
  expand_displacements(s, x, s.u);
  // (i) the cells: f_int and K at the iterate
  out.material = assemble_mechanics(m, d, s.u, d.gps ? x[static_cast<std::size_t>(d.ez())] : 0.0, dt, r,
                                    tangent ? &s.K : nullptr, s.magnitude);
  // (ii) the loads: pressures at t_new and the contact forces, node by node into the equations (r = f_int − f)
  std::fill(m.f.begin(), m.f.end(), 0.0);
  add_pressure_loads(m, t_new);
  std::size_t offset = 0;
  for (MoldContact& c : contacts) {
    c.add_implicit_forces(m, s.u, dt, m.f, std::span<double>(s.contact_tangent).subspan(offset, c.nodes().size() * 9));
    offset += c.nodes().size() * 9;
  }
  for (int node = 0; node < m.num_nodes; ++node) {
    const double* f = node3(m.f, node);
    if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0) continue;
    const double* R = d.rotation_of(node);
    for (int i = 0; i < dim; ++i) {
      double v = f[i];
      if (R) {
        v = 0.0;
        for (int j = 0; j < 3; ++j) v += R[i * 3 + j] * f[j];
      }
      const auto e = static_cast<std::size_t>(d.dof(node, i));
      r[e] -= v;
      s.magnitude[e] += std::abs(v);
    }
  }
  for (double v : s.magnitude) out.scale = std::max(out.scale, v);
  if (!tangent) {
    if (s.springs_set)
      for (std::size_t e = 0; e < s.spring.size(); ++e) {
        const double f = s.spring[e] * (x[e] - s.x_start[e]);
        r[e] += f;
        out.spring_force = std::max(out.spring_force, std::abs(f));
      }
    return out;
  }
  // (iii) the contact tangents −∂f_c/∂u, rotated like the forces (R K Rᵀ)
  offset = 0;
  for (const MoldContact& c : contacts) {
    for (std::size_t k = 0; k < c.nodes().size(); ++k, offset += 9) {
      const int node = c.nodes()[k];
      const double* kc = &s.contact_tangent[offset];
      const double* R = d.rotation_of(node);
      for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) {
          double v = 0.0;
          if (R) {
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) v += R[i * 3 + a] * kc[a * 3 + b] * R[j * 3 + b];
          } else {
            v = kc[i * 3 + j];
          }
          if (v != 0.0) s.K.add(d.dof(node, i), d.dof(node, j), -v);
        }
    }
  }
  // (iv) equations without stiffness are held; the others get the stabilizing springs of the step
  s.K.diagonal(s.diagonal);
  for (std::size_t e = 0; e < s.fixed.size(); ++e) {
    s.fixed[e] = s.prescribed[e] || s.diagonal[e] == 0.0;
    if (!s.springs_set) s.spring[e] = s.fixed[e] ? 0.0 : s.stabilization * std::abs(s.diagonal[e]);
    if (s.spring[e] == 0.0) continue;
    const double f = s.spring[e] * (x[e] - s.x_start[e]);
    r[e] += f;
    out.spring_force = std::max(out.spring_force, std::abs(f));
    s.K.add(static_cast<int>(e), static_cast<int>(e), s.spring[e]);
  }
  s.springs_set = true;
  return out;
}

}  // namespace meniscus
