// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>

#include "tapdyn/core/system.hpp"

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

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "bouncing-ball",
            .description = "exact impact map of a ball on a table s = A sin(omega t); phase phi = omega t, velocity in g/omega",
            .source = "Holmes, J. Sound Vib. 84, 173 (1982); Luck & Mehta, Phys. Rev. E 48, 3988 (1993)",
            .variables = {"phi", "v"}, .parameters = parameter_infos<BouncingBallMap>(),
            .default_ic = {0.6, 3.2}, .ic_low = {0.0, 2.0}, .ic_high = {2 * std::numbers::pi, 6.0},
            .constant_det = false, .plot_variable = 1};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"Gamma", 0, inf, true, false, "1", "normalised table acceleration A omega^2 / g"}, m.big_gamma);
    v(ParameterSpec{"e", 0, 1, true, false, "1", "restitution coefficient"}, m.e);
  }
};

}  // namespace tapdyn::maps
