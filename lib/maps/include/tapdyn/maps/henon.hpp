// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>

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
};

}  // namespace tapdyn::maps
