// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Hénon map x' = 1 − a x² + y, y' = b x. det J = −b, so λ1 + λ2 = ln|b|.
/// At a = 1.4, b = 0.3: λ = 0.41922, −1.62319 (Sprott 2003).
/// M. Hénon, Commun. Math. Phys. 50, 69–77 (1976).
struct HenonMap {
  using State = Eigen::Vector2d;  ///< (x, y)
  double a = 1.4;  ///< nonlinearity a
  double b = 0.3;  ///< contraction b (det J = −b), b != 0

  State operator()(const State& x) const {
    return State(1.0 - a * x(0) * x(0) + x(1), b * x(0));
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    Eigen::Matrix2d j;
    j << -2.0 * a * x(0), 1.0, b, 0.0;
    return j;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "henon", .description = "Henon map x' = 1 - a x^2 + y, y' = b x",
            .source = "M. Henon, Commun. Math. Phys. 50, 69 (1976)", .variables = {"x", "y"},
            .parameters = parameter_infos<HenonMap>(), .default_ic = {0.1, 0.1}, .ic_low = {-0.5, -0.2},
            .ic_high = {0.5, 0.2}, .constant_det = true};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"a", -inf, inf, false, false, "1", "nonlinearity"}, m.a);
    v(ParameterSpec{"b", -inf, inf, false, false, "1", "contraction, det J = -b"}, m.b);
  }
};

}  // namespace tapdyn::maps
