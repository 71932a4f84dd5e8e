// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>

namespace tapdyn::maps {

/// Logistic map x' = r x (1 − x). λ = ln 2 at r = 4; period doubling at r1 = 3,
/// r2 = 1 + √6, accumulating at r∞ = 3.5699456718709449.
/// R. M. May, Nature 261, 459 (1976); M. J. Feigenbaum, J. Stat. Phys. 19, 25 (1978).
struct LogisticMap {
  using State = Eigen::Matrix<double, 1, 1>;  ///< (x)
  double r = 4.0;  ///< growth rate r, in [0, 4] for orbits to stay in [0, 1]

  State operator()(const State& x) const { return State(r * x(0) * (1.0 - x(0))); }
  Eigen::Matrix<double, 1, 1> jacobian(const State& x) const {
    return Eigen::Matrix<double, 1, 1>(r * (1.0 - 2.0 * x(0)));
  }
};

}  // namespace tapdyn::maps
