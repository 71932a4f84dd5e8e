// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>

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
};

}  // namespace tapdyn::maps
