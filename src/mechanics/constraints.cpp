// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/constraints.hpp"

namespace meniscus {

void project_onto_symmetry_planes(const Model& m, std::vector<double>& w) {
  for (const SkewConstraint& c : m.skew_constraints) {
    double* x = node3(w, c.node);
    for (int k = 0; k < c.count; ++k) {
      const auto& q = c.q[k];
      const double wq = x[0] * q[0] + x[1] * q[1] + x[2] * q[2];
      for (int d = 0; d < 3; ++d) x[d] -= wq * q[d];
    }
  }
}

void apply_kinematic_bcs(Model& m, double t, double dt) {
  for (const KinematicBc& k : m.kinematic_bcs) {
    switch (k.kind) {
      case MechanicalBcKind::fixed:
        for (int d : k.dofs) m.v[d] = 0.0;
        break;
      case MechanicalBcKind::velocity: {
        const double vv = k.value(t + 0.5 * dt);
        for (int d : k.dofs) m.v[d] = vv;
        break;
      }
      case MechanicalBcKind::displacement: {
        const double un = k.value(t + dt);
        for (int d : k.dofs) m.v[d] = (un - m.u[d]) / dt;
        break;
      }
      default:
        break;
    }
  }
  project_onto_symmetry_planes(m, m.v);
  // A tie that contains a constrained node follows that node's condition.
  for (const Tie& tie : m.ties) {
    if (!tie.constrained) continue;
    for (int node : tie.nodes) {
      double& vv = node3(m.v, node)[tie.component];
      switch (tie.kind) {
        case MechanicalBcKind::velocity: vv = tie.value(t + 0.5 * dt); break;
        case MechanicalBcKind::displacement: vv = (tie.value(t + dt) - node3(m.u, node)[tie.component]) / dt; break;
        default: vv = 0.0; break;
      }
    }
  }
}

}  // namespace meniscus
