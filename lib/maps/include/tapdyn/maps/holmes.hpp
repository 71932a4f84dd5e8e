// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>
#include <cmath>

#include "tapdyn/core/wrap.hpp"

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Holmes' bouncing-ball map (high-bounce approximation):
///   φ' = φ + v (mod 2π),   v' = α v − γ cos(φ + v).
/// det J = α. The n-th period-1 orbit (v = 2πn, cos φ = −2πn(1−α)/γ) is a sink for
/// 2πn(1−α) < γ < √(4(1+α)² + 4π²n²(1−α)²).
/// P. J. Holmes, "The dynamics of repeated impacts with a sinusoidally vibrating table",
/// J. Sound Vib. 84(2), 173–189 (1982). See also: BouncingBallMap, ComMap.
struct HolmesMap {
  using State = Eigen::Vector2d;  ///< (φ phase in [0, 2π), v velocity)
  double alpha = 0.8;  ///< dissipation α (restitution), in (0, 1]
  double gamma = 3.0;  ///< forcing γ (dimensionless), >= 0

  State operator()(const State& x) const {
    const double s = x(0) + x(1);
    return State(wrap(s, 2 * std::numbers::pi), alpha * x(1) - gamma * std::cos(s));
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    const double gs = gamma * std::sin(x(0) + x(1));
    Eigen::Matrix2d j;
    j << 1.0, 1.0, gs, alpha + gs;
    return j;
  }
  State periods() const { return State(2 * std::numbers::pi, 0.0); }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "holmes",
            .description = "Holmes' bouncing-ball map (high-bounce limit): phi' = phi + v, v' = alpha v - gamma cos(phi + v)",
            .source = "P. J. Holmes, J. Sound Vib. 84, 173 (1982)", .variables = {"phi", "v"},
            .parameters = parameter_infos<HolmesMap>(), .default_ic = {1.0, 6.0}, .ic_low = {0.0, 0.0},
            .ic_high = {2 * std::numbers::pi, 12.0}, .constant_det = true, .plot_variable = 1};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"alpha", 0, 1, true, false, "1", "dissipation (restitution), det J = alpha"}, m.alpha);
    v(ParameterSpec{"gamma", 0, inf, false, false, "1", "forcing amplitude"}, m.gamma);
  }
};

}  // namespace tapdyn::maps
