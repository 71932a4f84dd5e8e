// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Delayed logistic map x' = y, y' = r y (1 − x). The fixed point (1 − 1/r, 1 − 1/r) loses
/// stability in a Neimark–Sacker bifurcation at r = 2 (det J = r x* = r − 1 = 1).
/// J. Maynard Smith, Mathematical Ideas in Biology (CUP 1968); D. G. Aronson, M. A. Chory,
/// G. R. Hall, R. P. McGehee, Commun. Math. Phys. 83, 303 (1982).
struct DelayedLogisticMap {
  using State = Eigen::Vector2d;  ///< (x, y) = (population last step, population now)
  double r = 1.9;  ///< growth rate r

  State operator()(const State& x) const { return State(x(1), r * x(1) * (1.0 - x(0))); }
  Eigen::Matrix2d jacobian(const State& x) const {
    Eigen::Matrix2d j;
    j << 0.0, 1.0, -r * x(1), r * (1.0 - x(0));
    return j;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "delayed-logistic",
            .description = "delayed logistic map x' = y, y' = r y (1 - x); Neimark-Sacker of the fixed point at r = 2",
            .source = "Aronson, Chory, Hall, McGehee, Commun. Math. Phys. 83, 303 (1982)",
            .variables = {"x", "y"}, .parameters = parameter_infos<DelayedLogisticMap>(),
            .default_ic = {0.4, 0.4}, .ic_low = {0.1, 0.1}, .ic_high = {0.9, 0.9}};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"r", -inf, inf, false, false, "1", "growth rate"}, m.r);
  }
};

}  // namespace tapdyn::maps
