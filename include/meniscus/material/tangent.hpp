// SPDX-License-Identifier: MIT
// Consistent (algorithmic) tangents dσ/dε of the material updates, for the implicit global Newton.
//
// Every law here returns along the trial deviator s* (radial return), with a pressure that is elastic:
//   σ = p I + ρ s*,   p = K (tr ε − 3ε_th),   s* = 2μ dev(ε − ε_ie,n),   ρ = σ̃/σ̃* (ratio of the returned
//   to the trial signed equivalent stress).
// With n = s*/|s*| and σ̃* = sign(det s*) √(3/2) |s*|, differentiating at fixed T (the staggered scheme solves
// the heat first) gives (docs/implicit.md, "Consistent tangents"):
//   D = K 1⊗1 + 2μ (ρ I_dev − β n⊗n),   β = 3μ dΔ/dσ̃* − (1 − ρ),
// where Δ is the increment of the equivalent inelastic strain the scalar backward-Euler equation returns:
//   J2 / liquid (σ_Y fixed):        3μ dΔ/dσ̃* = 1                       → β = ρ (Simo & Hughes 1998, Box 3.2)
//   creep, Φ(Δ) = σ̃* − 3μΔ − S(Δ) = 0:   3μ dΔ/dσ̃* = 3μ/(3μ + S′(Δ))   (implicit function theorem on Φ)
// with S the inverse law at ε̃_{n+1} = ε̃_n + Δ and S′ = dS/dΔ its total slope (rate and hardening parts). The
// result is symmetric: the flow direction is the trial deviator and the scalar equation depends on the strain
// only through σ̃*, so LDLᵀ/Cholesky may solve the mechanical system (Koric & Thomas 2006, IJNME 66:1955, derive
// the same structure for their two-equation form; Simo & Taylor 1985, CMAME 48:101, introduced the notion).
//
// Storage: row-major 6×6, D[i*6 + j] = ∂σ_i/∂γ_j in the Voigt order xx yy zz yz xz xy, with ENGINEERING shear
// strains γ = 2ε_ij (ABAQUS's DDSDDE convention), so that the matrix is symmetric whenever the operator is and
// K_e = Σ_q w_q Bᵀ D B with the usual engineering B. The material contract stores tensor shear strains; a
// caller perturbing PointInput::strain[3..5] by h changes γ by 2h.
//
// The tangent is a separate call fed by the update's result, so the explicit path never computes it.
#pragma once
#include <array>

#include "meniscus/core/voigt.hpp"
#include "meniscus/material/kozlowski.hpp"
#include "meniscus/material/material_point.hpp"  // Tangent6
#include "meniscus/material/zhu_delta_ferrite.hpp"

namespace meniscus {

/// K 1⊗1 + 2μ I_dev in engineering-shear form.
Tangent6 elastic_tangent(double bulk, double shear);

/// K 1⊗1 + 2μ (ρ I_dev − β n⊗n), n = deviator/|deviator| (a zero deviator gives the elastic part scaled by ρ).
Tangent6 radial_return_tangent(double bulk, double shear, double ratio, double beta, const Voigt6& deviator);

/// Total slope S′(Δ) = dS/dΔ of Kozlowski III's inverse law at the converged increment, MPa:
///   S(Δ) = h(ε̃_n + Δ) + (|Δ|/(A Δt))^(1/f3) sign Δ,  S′ = f1 f2 |ε̃_{n+1}|^(f2−1) + S_rate/(f3 |Δ|).
/// `eps_new` = ε̃_{n+1}, `increment` = Δ ≠ 0 (signed), dt > 0. +∞ where |ε̃_{n+1}| = 0 and f2 < 1.
double kozlowski_flow_slope(const KozlowskiCoefficients& c, double eps_new, double increment, double dt);

/// The same for Zhu's δ law: S(Δ) = K(ε̃_{n+1}) (|Δ|/(0.1 Δt))^(1/n),
///   S′ = K′(ε̃_{n+1}) sign(Δ) r + K r/(n |Δ|),   K′ = 1000 m K sign(ε̃)/(1 + 1000|ε̃|).
double zhu_flow_slope(const ZhuCoefficients& c, double eps_new, double increment, double dt);

/// 2-D use: the rows and columns {xx, yy, zz, xy} of D (plane strain reads the xx, yy, xy block; generalized
/// plane strain also the zz row and column), row-major 4×4.
std::array<double, 16> plane_block(const Tangent6& d);

}  // namespace meniscus
