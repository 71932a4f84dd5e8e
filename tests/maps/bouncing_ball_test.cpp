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
  int narrow = 0;
  for (int i = 0; i < 400; ++i) {
    const BouncingBallMap m{.big_gamma = 0.5 + 5.0 * u(rng), .e = 0.5};
    const double phi = 2 * pi * u(rng);
    const double v = m.big_gamma * std::cos(phi) + 1e-3 + 2.0 * u(rng) * u(rng);
    const double d = m.flight_time(phi, v);
    const double ref = brute_force_flight(m, phi, v);
    CAPTURE(m.big_gamma, phi, v, d, ref);
    REQUIRE(std::isfinite(d));
    // Never later than the brute-force root (bisection to ~1e-15; 1e-9 is far above both
    // codes' root accuracy and far below the 1e-4 grid step).
    REQUIRE(d <= ref + 1e-9);
    if (d < ref - 1e-9) {
      // The grid can step over a touch narrower than its step and report a later root.
      // Then d must be a genuine earlier root: the gap vanishes there to round-off of its
      // terms (|Γ sin| + |v d| + d²/2, each evaluated to ~1e-16 relative).
      const double gap = m.big_gamma * (std::sin(phi) - std::sin(phi + d)) + v * d - 0.5 * d * d;
      const double scale = 2 * m.big_gamma + std::abs(v * d) + 0.5 * d * d;
      CHECK(std::abs(gap) <= 1e-12 * scale);
      ++narrow;
    }
  }
  // Most flights have a transversal first root that the grid cannot miss; a narrow touch
  // needs a nearly grazing flight, which the draw makes rare (v − Γ cos φ small).
  INFO(narrow << " of 400 first roots were narrower than the brute-force grid");
  CHECK(narrow < 400);
}

TEST_CASE("bouncing ball: a touch far narrower than any sampling step is still the impact", "[physics]") {
  // Constructed grazing flights: for a take-off phase φ and touch time d0, the gap
  // g(d) = Γ(sin φ − sin(φ + d)) + v d − d²/2 is linear in (Γ, v), so g'(d0) = 0 and
  // g(d0) = −ε fix them: v = d0 + Γ cos(φ + d0), Γ = −(ε + d0²/2) / (S(d0) + d0 cos(φ + d0)),
  // S(d) = sin φ − sin(φ + d). The ball dips below the table only for a time
  // w = 2 √(2ε / g''(d0)) ≈ 1e-5 around d0 (ε = 1e-11), ten times below the brute-force step
  // of the test above and far below any step a sign-change search would take.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double eps = 1e-11;
  int built = 0, grid_missed = 0;
  for (int attempt = 0; attempt < 20000 && built < 25; ++attempt) {
    const double phi = 2 * pi * u(rng), d0 = 0.5 + 6.0 * u(rng);
    const double denom = std::sin(phi) - std::sin(phi + d0) + d0 * std::cos(phi + d0);
    const double big_gamma = -(eps + 0.5 * d0 * d0) / denom;
    if (!(big_gamma > 0.5 && big_gamma < 8.0)) continue;
    const double v = d0 + big_gamma * std::cos(phi + d0);
    const double curvature = big_gamma * std::sin(phi + d0) - 1.0;  // g''(d0)
    if (curvature < 0.5 || v < big_gamma * std::cos(phi) + 1e-2) continue;  // a dip, and a clear take-off
    const BouncingBallMap m{.big_gamma = big_gamma, .e = 0.5};
    auto gap = [&](double d) { return big_gamma * (std::sin(phi) - std::sin(phi + d)) + v * d - 0.5 * d * d; };
    // The touch must be the first contact: the gap stays clearly positive before it.
    bool clear = true;
    for (double d = 1e-3; d < d0 - 1e-2 && clear; d += 1e-3) clear = gap(d) > 1e-6;
    if (!clear) continue;
    ++built;
    const double width = 2.0 * std::sqrt(2.0 * eps / curvature);
    const double d = m.flight_time(phi, v);
    CAPTURE(big_gamma, phi, v, d0, d, width);
    // The first root is d0 − w/2 (to O(ε) from the cubic term); 1e-9 is far below w.
    CHECK(d >= d0 - width / 2 - 1e-9);
    CHECK(d <= d0);
    if (brute_force_flight(m, phi, v) > d0 + 1e-3) ++grid_missed;
  }
  REQUIRE(built == 25);
  // The cases are hard: the 1e-4 grid lands inside a dip of width w ≈ 1e-5 about one time
  // in ten, so it steps over most of them (seeded draw: the count is reproducible).
  INFO(grid_missed << " of 25 touches missed by the 1e-4 grid");
  CHECK(grid_missed >= 15);
}

TEST_CASE("bouncing ball: a ball that cannot take off has no image", "[unit]") {
  const BouncingBallMap m{.big_gamma = 2.0, .e = 0.5};
  // V <= Γ cos φ: the ball moves down relative to the table.
  CHECK_FALSE(m(BouncingBallMap::State(0.0, 1.0)).allFinite());
  CHECK_FALSE(m.jacobian(BouncingBallMap::State(0.0, 1.0)).allFinite());
}
