// SPDX-License-Identifier: MIT
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/maps/com_map.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using tapdyn::maps::ComMap;
constexpr double pi = std::numbers::pi;

TEST_CASE("com-map: one step by hand, tap window and rest", "[unit]") {
  const ComMap m{.rho = 0.8, .gamma = 2.0, .period = 2 * pi};
  // θ + v = 1.0 lands inside the tap window: v' = 0.8·0.5 + 2 cos 1.
  const auto y = m(ComMap::State(0.5, 0.5));
  CHECK_THAT(y(0), WithinRel(1.0, 1e-15));
  CHECK_THAT(y(1), WithinRel(0.4 + 2 * std::cos(1.0), 1e-15));
  // θ + v = 4 lands after the window (π, 2π): no forcing, v' = ρ v.
  const auto z = m(ComMap::State(3.0, 1.0));
  CHECK_THAT(z(0), WithinRel(4.0, 1e-15));
  CHECK_THAT(z(1), WithinRel(0.8, 1e-15));
  // Wrapping: θ + v = 2π + 0.5 ≡ 0.5 (mod P).
  const auto w = m(ComMap::State(2 * pi, 0.5));
  CHECK_THAT(w(0), WithinRel(0.5, 1e-14));
  // Negative θ + v wraps into [0, P).
  const auto n = m(ComMap::State(0.1, -0.6));
  CHECK_THAT(n(0), WithinRel(2 * pi - 0.5, 1e-14));
}

TEST_CASE("com-map: rest states and the tap-window fixed point", "[physics]") {
  // (θ, 0) with θ in (π, P) is a fixed point (no forcing outside the window): the column at rest.
  const ComMap m{.rho = 0.9, .gamma = 3.0, .period = 2 * pi};
  const auto y = m(ComMap::State(4.5, 0.0));
  CHECK(y(0) == 4.5);
  CHECK(y(1) == 0.0);
  // Fixed point with v = P: (1 − ρ) P = γ cos θ*.
  const double th = std::acos((1 - m.rho) * m.period / m.gamma);
  const auto f = m(ComMap::State(th, m.period));
  CHECK_THAT(f(0), WithinRel(th, 1e-13));
  CHECK_THAT(f(1), WithinRel(m.period, 1e-13));
}

TEST_CASE("com-map: the physical defaults reproduce gamma = 2 omega^2 a (1+e) N / g", "[unit]") {
  const tapdyn::maps::TapPhysical p{};
  const ComMap m = ComMap::from_physical(p);
  CHECK_THAT(m.gamma, WithinRel(2 * p.omega * p.omega * p.a * (1 + p.e) * p.n_particles / p.g, 1e-15));
  CHECK(ComMap{}.gamma == m.gamma);  // the struct default is the physical default
}
