// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <numbers>

namespace tapdyn::maps {

/// Exact impact map of a ball bouncing on a table s(t) = A sin ωt (no high-bounce
/// approximation). Units: phase φ = ωt, velocity in g/ω, so the table is Γ sin φ with
/// Γ = Aω²/g. From an impact at phase φ with post-impact ball velocity V the ball flies
///   X(φ + Δ) = Γ sin φ + V Δ − Δ²/2
/// until the first Δ > 0 with X = Γ sin(φ + Δ); then
///   φ' = φ + Δ (mod 2π),   V' = (1 + e) Γ cos φ' − e (V − Δ).
/// The impact is found by stepping with a rigorous lower bound on the gap (so no root,
/// grazing or not, is stepped over) to a bracket, then GSL's Brent solver. The Jacobian
/// follows by implicit differentiation of the flight equation.
/// A state whose take-off velocity relative to the table is not positive (the ball would
/// stick) has no image: the map returns NaN (Status::non_finite in analyses).
/// P. J. Holmes, J. Sound Vib. 84, 173 (1982); J. M. Luck, A. Mehta, Phys. Rev. E 48,
/// 3988 (1993); N. B. Tufillaro, T. Abbott, J. Reilly, An Experimental Approach to
/// Nonlinear Dynamics and Chaos (1992), ch. 4. See also: HolmesMap.
struct BouncingBallMap {
  using State = Eigen::Vector2d;  ///< (φ impact phase in [0, 2π), V post-impact velocity in g/ω)
  double big_gamma = 1.3;  ///< Γ = Aω²/g, normalised table acceleration (> 0); default: period-1 bouncing is stable
  double e = 0.5;          ///< restitution coefficient, in (0, 1]

  State operator()(const State& x) const;
  Eigen::Matrix2d jacobian(const State& x) const;
  State periods() const { return State(2 * std::numbers::pi, 0.0); }

  /// Flight time Δ > 0 to the next impact from (φ, V), or NaN if the ball cannot take off.
  double flight_time(double phi, double v) const;
};

}  // namespace tapdyn::maps
