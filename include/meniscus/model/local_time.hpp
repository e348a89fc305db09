// SPDX-License-Identifier: MIT
// Local time of a 3D Lagrangian piece of strand (Koric, Hibbeler & Thomas 2009, §6.2, eq. 29): the piece moves
// down the mold with the casting speed V_c along +z, its leading edge (z = z_lead, the deepest section) at the
// meniscus at t = 0. A point at z reaches the meniscus at
//   t_in(z) = (z_lead − z) / V_c
// and is then at depth Z = Z_m + V_c (t − t_in) below the mold top. Before t_in it is above the meniscus: no mold
// heat flow, no contact, no ferrostatic load. A 2D slice (or a 3D piece without local time) has t_in = 0.
#pragma once

namespace meniscus {

struct LocalTime {
  bool active = false;
  double casting_speed = 0.0;  ///< V_c, m/s
  double leading_edge = 0.0;   ///< z_lead, m: the z of the section that is at the meniscus at t = 0

  /// t_in of a point at z, s (0 when not active).
  double entry_time(double z) const { return active ? (leading_edge - z) / casting_speed : 0.0; }
};

}  // namespace meniscus
