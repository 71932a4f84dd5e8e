// SPDX-License-Identifier: MIT
#include <Eigen/Core>
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/core/wrap.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;

TEST_CASE("wrap reduces into [0, P) and circle distances are symmetric", "[unit]") {
  constexpr double p = 2 * std::numbers::pi;
  for (double x : {-1e6, -7.0, -p, -1e-300, 0.0, 1.0, p, 3 * p + 0.5, 1e9}) {
    const double w = wrap(x, p);
    CAPTURE(x, w);
    CHECK(w >= 0.0);
    CHECK(w < p);
  }
  CHECK(wrap(-1e-17, p) < p);  // fmod(-tiny) + P rounds to P: must map to 0, not P
  CHECK_THAT(circle_distance(0.01, p - 0.01, p), WithinRel(0.02, 1e-12));
  CHECK(circle_distance(1.0, 3.0, 0.0) == 2.0);
  const Eigen::Vector2d a(0.001, 5.0), b(p - 0.001, 5.0), per(p, 0.0);
  CHECK_THAT(wrapped_distance(a, b, per), WithinRel(0.002, 1e-9));
}
