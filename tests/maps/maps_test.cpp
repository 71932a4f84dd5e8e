// SPDX-License-Identifier: MIT
#include <numbers>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/maps/catalogue.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn::maps;
constexpr double pi = std::numbers::pi;

TEST_CASE("Henon fixed points solve x = 1 - a x^2 + b x", "[physics]") {
  const HenonMap m{};
  const double x = (-(1 - m.b) + std::sqrt((1 - m.b) * (1 - m.b) + 4 * m.a)) / (2 * m.a);
  const auto y = m(HenonMap::State(x, m.b * x));
  CHECK_THAT(y(0), WithinRel(x, 1e-15));
  CHECK_THAT(y(1), WithinRel(m.b * x, 1e-15));
}

TEST_CASE("Holmes period-1 orbit at v = 2 pi n", "[physics]") {
  const HolmesMap m{.alpha = 0.8, .gamma = 3.0};
  const double c = -2 * pi * (1 - m.alpha) / m.gamma;
  const double phi = 2 * pi - std::acos(c);
  const auto y = m(HolmesMap::State(phi, 2 * pi));
  CHECK_THAT(y(0), WithinRel(phi, 1e-14));
  CHECK_THAT(y(1), WithinRel(2 * pi, 1e-14));
}

TEST_CASE("standard map keeps the torus and has the elliptic point (pi, 0)", "[unit]") {
  const StandardMap m{.k = 1.5};
  const auto y = m(StandardMap::State(pi, 0.0));
  CHECK_THAT(y(0), WithinRel(pi, 1e-15));
  CHECK(std::abs(y(1)) < 1e-15);
  const auto z = m(StandardMap::State(6.0, 3.0));
  CHECK(z(0) >= 0.0);
  CHECK(z(0) < 2 * pi);
  CHECK(z(1) >= -pi);
  CHECK(z(1) < pi);
  // Trace at (π, 0) is 2 − K: elliptic for 0 < K < 4 (Chirikov 1979).
  CHECK_THAT(m.jacobian(StandardMap::State(pi, 0.0)).trace(), WithinRel(2 - m.k, 1e-15));
}

TEST_CASE("logistic fixed point 1 - 1/r and Ikeda, Lozi by hand", "[unit]") {
  const LogisticMap l{.r = 2.5};
  CHECK_THAT(l(LogisticMap::State(0.6))(0), WithinRel(0.6, 1e-15));
  const LoziMap z{};
  const auto y = z(LoziMap::State(-0.5, 0.2));
  CHECK_THAT(y(0), WithinRel(1 - 1.7 * 0.5 + 0.2, 1e-15));
  CHECK_THAT(y(1), WithinRel(-0.25, 1e-15));
  const IkedaMap ik{};
  const auto w = ik(IkedaMap::State(0.0, 0.0));  // t = κ − η: image a + u·0
  CHECK(w(0) == 1.0);
  CHECK(w(1) == 0.0);
}
