// SPDX-License-Identifier: MIT
// Conformance of every catalogue map (the alternatives of maps::AnyMap, so a new map is
// tested without editing a list): finite deterministic images, analytic Jacobians agreeing
// with central differences, constant determinants where the catalogue says so.
#include <Eigen/LU>

#include "support/catch.hpp"
#include "support/conformance.hpp"

using namespace tapdyn;

// Central differences with h = ∛ε·max(1,|x|) are good to about ε^(2/3) ≈ 4e-11 relative
// for smooth maps; 1e-6 allows for curvature (O(h²·f''')) and for the bouncing ball's
// root solve (Brent to 4ε relative) yet catches any wrong sign, index or factor.
constexpr double jacobian_rtol = 1e-6;

TEMPLATE_LIST_TEST_CASE("analytic Jacobian agrees with central differences", "[conformance]", testing::BuiltinMaps) {
  if constexpr (!has_jacobian<TestType>) {
    return;  // no analytic Jacobian (e.g. the tapped balls): analyses use central differences
  } else {
  const TestType m{};
  std::mt19937_64 rng(20261213);
  for (int i = 0; i < 200; ++i) {
    const auto x = testing::random_state(m, rng);
    const auto ja = m.jacobian(x);
    const auto jf = finite_difference_jacobian(m, x);
    CAPTURE(x.transpose(), ja, jf);
    const double scale = std::max(1.0, ja.cwiseAbs().maxCoeff());
    REQUIRE((ja - jf).cwiseAbs().maxCoeff() <= jacobian_rtol * scale);
  }
  }
}

TEMPLATE_LIST_TEST_CASE("map images are finite and deterministic", "[conformance]", testing::BuiltinMaps) {
  const TestType m{};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    const auto x = testing::random_state(m, rng);
    const auto y1 = m(x);
    const auto y2 = TestType{}(x);
    REQUIRE(y1.allFinite());
    REQUIRE(y1 == y2);  // bit-identical: evaluation has no hidden state
  }
}

TEMPLATE_LIST_TEST_CASE("maps with constant det J have exactly the analytic value", "[conformance]", testing::BuiltinMaps) {
  const TestType m{};
  const auto& entry = maps::info(maps::AnyMap(m));
  const auto expected = testing::expected_det(m);
  // The catalogue's flag and the independent closed forms below must agree.
  REQUIRE(entry.constant_det == expected.has_value());
  if (!expected) return;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const auto j = tapdyn::jacobian(m, testing::random_state(m, rng));  // maps with constant det have an analytic one
    // Derived bound for ad − bc in floating point: each entry carries <= ~2ε relative
    // error from its own evaluation, each product and the difference one more rounding:
    // |error| <= 8ε(|ad| + |bc|).
    const double bound = 8 * std::numeric_limits<double>::epsilon() *
                         (std::abs(j(0, 0) * j(1, 1)) + std::abs(j(0, 1) * j(1, 0)));
    CAPTURE(j, *expected);
    REQUIRE(std::abs(j.determinant() - *expected) <= bound);
  }
}
