// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>
#include <cmath>

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Lozi map x' = 1 − a |x| + y, y' = b x: the piecewise-linear Hénon map. det J = −b.
/// R. Lozi, J. Phys. Colloques 39, C5-9 (1978). Jacobian undefined on x = 0 (measure zero;
/// the one-sided derivative for x >= 0 is used).
struct LoziMap {
  using State = Eigen::Vector2d;  ///< (x, y)
  double a = 1.7;  ///< slope a
  double b = 0.5;  ///< contraction b (det J = −b), b != 0

  State operator()(const State& x) const {
    return State(1.0 - a * std::abs(x(0)) + x(1), b * x(0));
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    Eigen::Matrix2d j;
    j << (x(0) >= 0.0 ? -a : a), 1.0, b, 0.0;
    return j;
  }
  /// Smooth piece of the step from x: the kink of |x| at x = 0 is a border-collision boundary.
  long long piece(const State& x) const { return x(0) >= 0.0 ? 1 : 0; }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "lozi", .description = "Lozi map x' = 1 - a |x| + y, y' = b x",
            .source = "R. Lozi, J. Phys. Colloques 39, C5-9 (1978)", .variables = {"x", "y"},
            .parameters = parameter_infos<LoziMap>(), .default_ic = {0.1, 0.1}, .ic_low = {-0.5, -0.2},
            .ic_high = {0.5, 0.2}, .constant_det = true};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"a", -inf, inf, false, false, "1", "slope"}, m.a);
    v(ParameterSpec{"b", -inf, inf, false, false, "1", "contraction, det J = -b"}, m.b);
  }
};

}  // namespace tapdyn::maps
