// SPDX-License-Identifier: MIT
// Distributed surface loads: a pressure p(t) on a facet set, the traction −p n lumped to the facet nodes as
// f_a = −p ∫ N_a n dA (outward n). The ferrostatic load of the liquid pool is one, p = ρ_l g V_c t; on a 3D piece
// with local time (local_time.hpp, eq. 29) node a carries p(t − t_in(z_a)).
#pragma once

#include "meniscus/model/model.hpp"

namespace meniscus {

/// Adds the pressure loads at time t into model.f at the facet nodes this rank owns (their own terms of the
/// nodal sum).
void add_pressure_loads(Model& model, double t);

}  // namespace meniscus
