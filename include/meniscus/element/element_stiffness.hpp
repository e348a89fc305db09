// SPDX-License-Identifier: MIT
// Element residual and tangent stiffness of the implicit mechanics and heat (small strain), for quad4 (plane
// strain, generalized plane strain) and hex8, full 2^D-point integration or one point with Flanagan–Belytschko
// hourglass stiffness. The residual is the explicit internal force of mechanics/internal_force.hpp with the
// opposite sign and without bulk viscosity (a quasi-static step has no volumetric ringing to damp):
//
//   r_a,i = Σ_q w_q Σ_j σ_ij,q b_a,j,q + k_hg Σ_k γ_k,a (γ_k · u_i)                           (paper eq. 14)
//   K_e   = Σ_q w_q B_qᵀ D_q B_q + k_hg Σ_k γ_k γ_kᵀ ⊗ I_D                                      (paper eq. 11)
//   k_hg  = c_hg (λ + 2μ) V Σ_a |b_a|² / 8      (Flanagan & Belytschko 1981, IJNME 17:679; λ, μ elastic at T)
//
// B is the engineering strain–displacement matrix (γ_ij = 2ε_ij rows) and D = dσ/dγ the material's consistent
// tangent (material/tangent.hpp). k_hg depends on T only, so its stiffness is exact. Generalized plane strain
// adds one global DOF e_z (ε_zz = e_z in every cell): its residual is r_z = Σ_q w_q σ_zz (the explicit's
// out-of-plane force with the sign flipped), and its couplings k_z = Σ_q w_q B_qᵀ D_q[:, zz], k_zz = Σ_q w_q D_zz,zz.
//
// Heat (paper eqs. 12–13, lumped capacity like the explicit): the cell's conduction residual and Jacobian with
// k evaluated at the cell-mean temperature T̄ (as the explicit kernel does):
//   r_a = k(T̄) Σ_b G_ab T_b,   J_ab = k(T̄) G_ab + k′(T̄) (1/n) Σ_c G_ac T_c,   G = ∫ ∇N·∇N dV
// (G from the pair conductances of ElementGeometry: G_ab = −c_ab for a ≠ b, G_aa = Σ_b c_ab). The k′ term makes J
// unsymmetric; the capacity C_a (dH/dT)_a / Δt is nodal and added by the assembly.
//
// Element DOF order: node-major, a*D + i (no z component in 2D), then e_z.
#pragma once
#include <array>

#include "meniscus/core/voigt.hpp"
#include "meniscus/element/element_geometry.hpp"

namespace meniscus {

/// One cell of an ElementGeometry as the implicit kernels read it.
struct CellGeometry {
  int dim = 2, nodes = 4, points = 1, hourglass_modes = 0;
  const double* gradient = nullptr;   ///< ∂N_a/∂x_d at the points [(q*nodes + a)*dim + d]
  const double* weight = nullptr;     ///< w_q det J_q [q]
  const double* hourglass = nullptr;  ///< γ_k,a [k*nodes + a] (reduced integration only)
  double hourglass_scale = 0.0;       ///< V Σ_a |b_a|²
  const double* conduction = nullptr; ///< pair conductances c_ab, a < b
};

CellGeometry cell_geometry(const ElementGeometry& g, int cell);

/// Strain (tensor shear, the material contract's) at point q from ue[a*3 + i] (Model::u's layout) and e_z
/// (used only in 2D; pass 0 for plane strain). The same arithmetic as the explicit kernel.
Voigt6 cell_strain(const CellGeometry& g, int q, const double* ue, double ez);

/// k_hg = c_hg (λ + 2μ) V Σ_a|b_a|² / 8, N/m (per unit thickness in 2D), as the explicit kernel computes it.
inline double hourglass_stiffness(double coefficient, double lambda, double mu, double hourglass_scale) {
  return coefficient * (lambda + 2.0 * mu) * hourglass_scale / 8.0;
}

/// Number of element DOFs: nodes·dim (+1 with generalized plane strain).
inline int element_dofs(const CellGeometry& g, bool gps) { return g.nodes * g.dim + (gps ? 1 : 0); }

/// Adds the internal-force residual of one cell to re[element_dofs] (e_z last when gps) from the point stresses
/// `stress[q]`, the hourglass stiffness `khg` (0 for full integration) and the displacements ue[a*3 + i].
void add_element_residual(const CellGeometry& g, const Voigt6* stress, double khg, const double* ue, bool gps,
                          double* re);

/// Adds the tangent stiffness of one cell to Ke (row-major element_dofs²) from the point tangents
/// `tangent[q*36 ..]` (dσ/dγ, 6×6 row-major) and `khg`.
void add_element_stiffness(const CellGeometry& g, const double* tangent, double khg, bool gps, double* Ke);

/// Conduction residual re[a] = k Σ_b G_ab T_b and, when Je is given, the Jacobian Je (row-major n²) with the
/// conductivity k = k(T̄) and its slope dk = k′(T̄) at the cell mean; both are added.
void add_element_conduction(const CellGeometry& g, double k, double dk, const double* Te, double* re, double* Je);

}  // namespace meniscus
