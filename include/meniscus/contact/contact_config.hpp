// SPDX-License-Identifier: MIT
// A [[contact]] of the deck: a rigid mold wall against the strand's outer surface, node-to-polyline penalty
// contact with Coulomb friction and the gap-dependent heat transfer of Koric, Hibbeler & Thomas (2009) eq. 28, or
// a prescribed heat flux or coefficient (a measured mold profile) in its place. The polyline lies in the x-y
// plane; in 3D it is extruded along z.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "meniscus/core/source_ref.hpp"
#include "meniscus/core/table.hpp"

namespace meniscus {

/// How heat crosses a contact: the gap law of eq. 28, or a measured profile that replaces it.
enum class ContactHeat { gap_law, flux, coefficient };

struct ContactConfig {
  SourceRef where;
  std::string group;  ///< facet set of the strand surface that may touch the mold
  std::vector<std::array<double, 3>> mold;  ///< polyline vertices at t = 0, m (z ignored)
  Table1D velocity_x{0.0}, velocity_y{0.0};  ///< rigid translation velocity of the mold, m/s vs time s
  double taper = 0.0;          ///< 1/m: fraction of the mold width lost per metre below the meniscus
  double casting_speed = 0.0;  ///< m/s: distance below the meniscus is casting_speed · t
  std::array<double, 3> taper_center{};  ///< m: the taper shrinks the mold towards this point
  double friction = 0.1;       ///< Coulomb coefficient μ
  double penalty_scale = 1.0;  ///< k_pen = scale · (λ+2μ) ∫N dA / h of the adjacent cell
  Table1D mold_temperature{150.0};  ///< hot-face temperature, °C vs time s
  double critical_gap = 1.0e-4;     ///< d0, m: h = h(d0) for gaps below it
  Table1D gas_conductivity;         ///< W/(m K) vs mean gap temperature °C (default: air, Incropera)
  double contact_resistance = 0.0;  ///< R_c, m² K/W
  double strand_emissivity = 0.8, mold_emissivity = 0.5;
  ContactHeat heat = ContactHeat::gap_law;
  Table1D heat_flux;                  ///< W/m² out of the strand vs time s (heat = flux)
  Table1D heat_transfer_coefficient;  ///< W/(m² K) vs time s: q = h (T_mold − T) into the strand (heat = coefficient)
  bool adjust = false;                ///< move a mold that starts inside the strand out to touch it (mold_placement.hpp)
  double damping = 0.0;               ///< τ, s: implicit viscous contact damping −τ k ġ n (0: none)
  double damping_clearance = 1.0e-4;  ///< m: the damping fades from full at contact to none at this gap
};

}  // namespace meniscus
