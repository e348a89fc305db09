// SPDX-License-Identifier: MIT
#include "meniscus/contact/implicit_contact.hpp"

#include <cmath>

namespace meniscus {

ContactPointResponse implicit_contact_point(const ContactPointInput& in) {
  ContactPointResponse r;
  const auto& n = in.normal;
  double P[9];  // I − n⊗n
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P[i * 3 + j] = (i == j ? 1.0 : 0.0) - n[i] * n[j];
  // (i) viscous damping, on open nodes within the clearance as well
  const double w = in.gap_start <= 0.0 ? 1.0 : in.gap_start < in.clearance ? 1.0 - in.gap_start / in.clearance : 0.0;
  if (in.damping > 0.0 && w > 0.0 && in.dt > 0.0) {
    const double c = in.damping * in.stiffness * w / in.dt;
    const double fd = -c * (in.gap - in.gap_start);
    for (int i = 0; i < 3; ++i) {
      r.force[i] += fd * n[i];
      for (int j = 0; j < 3; ++j) {
        // the normal turns in the x-y plane only (the mold is a profile extruded along z)
        const double turn = i < 2 && j < 2 ? P[i * 3 + j] : 0.0;
        r.tangent[i * 3 + j] += -c * (n[i] * n[j] + (in.gap - in.gap_start) * in.curvature * turn);
      }
    }
  }
  if (in.gap >= 0.0) return r;  // open: no penalty, no friction (f_t = 0)
  // (ii) penalty normal force
  r.in_contact = true;
  const double k = in.stiffness;
  const double fn = -k * in.gap;
  r.normal_force = fn;
  for (int i = 0; i < 3; ++i) {
    r.force[i] += fn * n[i];
    for (int j = 0; j < 3; ++j) r.tangent[i * 3 + j] += -k * n[i] * n[j];
  }
  // (iii) friction: elastic-slip predictor in the current tangent plane, then the return to the Coulomb cone
  double trial[3], mag2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    double t = 0.0;
    for (int j = 0; j < 3; ++j) t += P[i * 3 + j] * (in.friction_start[j] - k * in.slip[j]);
    trial[i] = t;
    mag2 += t * t;
  }
  const double mag = std::sqrt(mag2), limit = in.friction * fn;
  if (mag <= limit || mag == 0.0) {
    for (int i = 0; i < 3; ++i) {
      r.friction[i] = trial[i];
      for (int j = 0; j < 3; ++j) r.tangent[i * 3 + j] += -k * P[i * 3 + j];
    }
  } else {
    r.slipping = true;
    double t[3];
    for (int i = 0; i < 3; ++i) t[i] = trial[i] / mag, r.friction[i] = limit * t[i];
    const double a = limit * k / mag;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double tp = 0.0;  // ((I − t̂⊗t̂) P)_ij
        for (int l = 0; l < 3; ++l) tp += ((i == l ? 1.0 : 0.0) - t[i] * t[l]) * P[l * 3 + j];
        r.tangent[i * 3 + j] += in.friction * t[i] * (-k * n[j]) - a * tp;
      }
    // the dissipated work as the explicit law counts it: the friction limit times the tangential slip
    double s2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      double s = 0.0;
      for (int j = 0; j < 3; ++j) s += P[i * 3 + j] * in.slip[j];
      s2 += s * s;
    }
    r.slip_work = limit * std::sqrt(s2);
  }
  for (int i = 0; i < 3; ++i) r.force[i] += r.friction[i];
  return r;
}

}  // namespace meniscus
