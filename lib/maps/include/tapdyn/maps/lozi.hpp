// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cmath>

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
};

}  // namespace tapdyn::maps
