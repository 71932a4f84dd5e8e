// SPDX-License-Identifier: MIT
// The exact tapped-ball maps against closed-form flights on the resting floor.
#include <cmath>
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"

using namespace tapdyn;
using namespace tapdyn::maps;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Hand-summed bounces on a resting floor: a ball leaving the floor at s0 with w bounces with
// flights 2 w e^k / g; returns the state (h, v) at time T (after the tap's end).
Eigen::Vector2d bounce_state(double s0, double w, double e, double g, double t_end) {
  double s = s0;
  for (int k = 0; k < 10000; ++k) {
    const double flight = 2.0 * w / g;
    if (s + flight > t_end) {
      const double d = t_end - s;
      return {w * d - 0.5 * g * d * d, w - g * d};
    }
    s += flight;
    w *= e;
    if (w < 1e-12) break;
  }
  return {0.0, 0.0};
}
}  // namespace

TEST_CASE("tapped ball: a resting ball is launched at (1 + e) a pi/tau and its bounces are summed exactly",
          "[physics]") {
  // a = 0.5 cm, tau = 0.05 s: launch v = 1.5 * 0.5 pi/0.05 = 47.12 cm/s; 2v/g = 0.0961 s > tau, so the
  // ball lands on the resting floor and bounces there. Expected values are hand-summed flights.
  const double a = 0.5, tau = 0.05, e = 0.5, g = 981.0;
  const double v = (1.0 + e) * a * std::numbers::pi / tau;
  for (double period : {0.1, 0.15, 0.18, 0.3}) {
    CAPTURE(period);
    const TappedBallMap m{a, tau, period, e, g, 0.0};
    const Eigen::Vector2d x = m(Eigen::Vector2d(0.0, 0.0));
    const Eigen::Vector2d expected = bounce_state(0.0, v, e, g, period);
    CAPTURE(x.transpose(), expected.transpose());
    // Round-off of the closed-form sums (a few ulps of 50 cm/s); 1e-9 is a wide margin.
    CHECK_THAT(x(0), WithinAbs(expected(0), 1e-9));
    CHECK_THAT(x(1), WithinAbs(expected(1), 1e-9));
    const TapBallEvents ev = m.events(Eigen::Vector2d(0.0, 0.0));
    CHECK(ev.took_off);
    CHECK_THAT(ev.t_takeoff, WithinAbs(0.0, 0.0));
    CHECK_THAT(ev.v_takeoff, WithinRel(v, 1e-14));
    CHECK_THAT(ev.t_apex, WithinRel(v / g, 1e-14));
    CHECK_THAT(ev.y_apex, WithinRel(v * v / (2.0 * g), 1e-12));
    CHECK(ev.impacted);
    CHECK_THAT(ev.t_impact, WithinRel(2.0 * v / g, 1e-12));
    CHECK_THAT(ev.v_impact, WithinRel(-v, 1e-12));
    CHECK(ev.in_flight_at_next_tap == (2.0 * v / g >= period));
  }
}

TEST_CASE("tapped ball: a ball landing on the moving floor meets it there, and stays above it in flight",
          "[physics]") {
  // a = 0.2 cm: launch 23.88 cm/s, 2v/g = 0.0487 s < tau: the ball lands during the tap.
  const TappedBallMap m{0.2, 0.05, 0.1, 0.9, 981.0, 0.0};
  const TapBallEvents ev = m.events(Eigen::Vector2d(0.0, 0.0));
  REQUIRE(ev.impacted);
  const double v = ev.v_takeoff, g = 981.0, k = std::numbers::pi / 0.05;
  auto ball = [&](double s) { return v * s - 0.5 * g * s * s; };
  auto floor = [&](double s) { return s < 0.05 ? 0.2 * std::sin(k * s) : 0.0; };
  CAPTURE(ev.t_impact, ev.v_impact);
  CHECK(ev.t_impact < 0.05);
  // At the impact the gap is zero to the root solver's tolerance (1e-15 s × 30 cm/s).
  CHECK_THAT(ball(ev.t_impact) - floor(ev.t_impact), WithinAbs(0.0, 1e-12));
  for (int i = 1; i < 1000; ++i) {
    const double s = ev.t_impact * i / 1000.0;
    CHECK(ball(s) >= floor(s));
  }
  CHECK_THAT(ev.v_impact, WithinRel(v - g * ev.t_impact, 1e-12));
}

TEST_CASE("tapped ball with two restitutions: e_launch sets the launch, e the landings", "[physics]") {
  const double a = 0.5, tau = 0.05, g = 981.0, period = 0.18;
  const TappedBallTwoRestitutionMap m{a, tau, period, 0.3, 0.8, g, 0.0};
  const double v = 1.8 * a * std::numbers::pi / tau;
  const Eigen::Vector2d x = m(Eigen::Vector2d(0.0, 0.0));
  const Eigen::Vector2d expected = bounce_state(0.0, v, 0.3, g, period);
  CAPTURE(x.transpose(), expected.transpose());
  CHECK_THAT(x(0), WithinAbs(expected(0), 1e-9));
  CHECK_THAT(x(1), WithinAbs(expected(1), 1e-9));
  // With e_launch = e the two maps are the same map.
  const TappedBallMap one{a, tau, period, 0.3, g, 0.0};
  const TappedBallTwoRestitutionMap two{a, tau, period, 0.3, 0.3, g, 0.0};
  for (double h : {0.0, 0.1, 0.4})
    for (double w : {-10.0, 0.0, 15.0}) {
      const Eigen::Vector2d y1 = one(Eigen::Vector2d(h, h > 0 ? w : 0.0)), y2 = two(Eigen::Vector2d(h, h > 0 ? w : 0.0));
      CHECK(y1 == y2);
    }
}

TEST_CASE("tapped-ball catalogue entries: units in the names, cross-checks of tau and T", "[unit]") {
  const auto& e = find_map("tapped-ball");
  CHECK(e.parameters.front().name == "a_cm");
  CHECK(e.parameters.front().units == "cm");
  CHECK_THROWS_WITH(make_map("tapped-ball", std::vector<tapdyn::Assignment>{{"T_s", 0.01}}),
                    Catch::Matchers::Contains("T_s = 0.01"));
  // The com-map's SI amplitude name does not exist here: no silent metres.
  CHECK_THROWS_WITH(make_map("tapped-ball", std::vector<tapdyn::Assignment>{{"a", 0.0015}}),
                    Catch::Matchers::Contains("unknown parameter 'a'"));
  const AnyMap m = make_map("tapped-ball-2e", std::vector<tapdyn::Assignment>{{"e_launch", 0.7}});
  CHECK(std::get<TappedBallTwoRestitutionMap>(m).e_launch == 0.7);
  // A negative height has no image.
  CHECK_FALSE(TappedBallMap{}(Eigen::Vector2d(-0.1, 0.0)).allFinite());
}
