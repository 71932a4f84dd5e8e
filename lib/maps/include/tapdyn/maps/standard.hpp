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

/// Chirikov standard map on the torus:
///   p' = p + K sin θ (mod 2π, in [−π, π)),   θ' = θ + p' (mod 2π, in [0, 2π)).
/// Area-preserving (det J = 1); λ1 ≈ ln(K/2) for large K.
/// B. V. Chirikov, Phys. Rep. 52, 263 (1979); J. M. Greene, J. Math. Phys. 20, 1183 (1979).
/// See also: HolmesMap (its dissipative relative).
struct StandardMap {
  using State = Eigen::Vector2d;  ///< (θ in [0, 2π), p in [−π, π))
  double k = 0.971635406;  ///< kick strength K (dimensionless); default: Greene's critical value K_c

  State operator()(const State& x) const {
    constexpr double two_pi = 2 * std::numbers::pi;
    const double p = x(1) + k * std::sin(x(0));
    return State(wrap(x(0) + p, two_pi), wrap(p + std::numbers::pi, two_pi) - std::numbers::pi);
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    const double kc = k * std::cos(x(0));
    Eigen::Matrix2d j;
    j << 1.0 + kc, 1.0, kc, 1.0;
    return j;
  }
  State periods() const { return State(2 * std::numbers::pi, 2 * std::numbers::pi); }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "standard",
            .description = "Chirikov standard map on the torus: p' = p + K sin th, th' = th + p' (both mod 2 pi)",
            .source = "B. V. Chirikov, Phys. Rep. 52, 263 (1979)", .variables = {"theta", "p"},
            .parameters = parameter_infos<StandardMap>(), .default_ic = {1.0, 0.5},
            .ic_low = {0.0, -std::numbers::pi}, .ic_high = {2 * std::numbers::pi, std::numbers::pi},
            .constant_det = true, .plot_variable = 1};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"k", -inf, inf, false, false, "1", "kick strength K (default: Greene's K_c)"}, m.k);
  }
};

}  // namespace tapdyn::maps
