// SPDX-License-Identifier: MIT
#include <numbers>
#include <random>

#include "support/catch.hpp"
#include "tapdyn/maps/bouncing_ball.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using tapdyn::maps::BouncingBallMap;
constexpr double pi = std::numbers::pi;

namespace {
/// First sign change of the gap by brute force on a fine grid, refined by bisection.
double brute_force_flight(const BouncingBallMap& m, double phi, double v) {
  auto gap = [&](double d) { return m.big_gamma * (std::sin(phi) - std::sin(phi + d)) + v * d - 0.5 * d * d; };
  const double h = 1e-4;
  double a = h * 1e-3;
  for (double b = h; b < 200.0; b += h) {
    if (gap(b) <= 0.0) {
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (a + b);
        (gap(mid) > 0.0 ? a : b) = mid;
      }
      return 0.5 * (a + b);
    }
    a = b;
  }
  return std::nan("");
}
}  // namespace

TEST_CASE("bouncing ball: the period-1 orbit is a fixed point", "[physics]") {
  // Period-1 bouncing (flight 2πn): V = πn and cos φ* = πn(1 − e)/((1 + e)Γ), from
  // the flight equation at Δ = 2πn and the impact law (Holmes 1982; Luck & Mehta 1993).
  for (int n : {1, 2}) {
    const BouncingBallMap m{.big_gamma = 3.0, .e = 0.5};
    const double phi = std::acos(pi * n * (1 - m.e) / ((1 + m.e) * m.big_gamma));
    const auto y = m(BouncingBallMap::State(phi, pi * n));
    CAPTURE(n);
    CHECK_THAT(y(0), WithinRel(phi, 1e-12));  // Brent to 4ε relative on Δ = 2πn
    CHECK_THAT(y(1), WithinRel(pi * n, 1e-12));
  }
}

TEST_CASE("bouncing ball: impact is the first root, never a later one", "[physics]") {
  // Against an independent brute-force scan (step 1e-4, then bisection) over random take-offs,
  // including low, nearly grazing flights where a sign-change test on coarse steps skips roots.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const BouncingBallMap m{.big_gamma = 0.5 + 5.0 * u(rng), .e = 0.5};
    const double phi = 2 * pi * u(rng);
    const double v = m.big_gamma * std::cos(phi) + 1e-3 + 2.0 * u(rng) * u(rng);
    const double d = m.flight_time(phi, v);
    const double ref = brute_force_flight(m, phi, v);
    CAPTURE(m.big_gamma, phi, v, d, ref);
    REQUIRE(std::isfinite(d));
    // The brute-force grid can miss a touch narrower than its step (then it reports a later
    // root); otherwise both find the same root to bisection accuracy.
    REQUIRE(d <= ref + 1e-9);
    if (std::abs(d - ref) < 1e-9) ++checked;
  }
  CHECK(checked >= 390);
}

TEST_CASE("bouncing ball: a ball that cannot take off has no image", "[unit]") {
  const BouncingBallMap m{.big_gamma = 2.0, .e = 0.5};
  // V <= Γ cos φ: the ball moves down relative to the table.
  CHECK_FALSE(m(BouncingBallMap::State(0.0, 1.0)).allFinite());
  CHECK_FALSE(m.jacobian(BouncingBallMap::State(0.0, 1.0)).allFinite());
}
