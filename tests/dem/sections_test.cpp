// SPDX-License-Identifier: MIT
// Section events (take-off, apex, impact) against the analytic flight of one sphere, and on a column.
#include <cmath>
#include <numbers>
#include <vector>

#include "dem/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"

using namespace tapdyn;
using namespace tapdyn::dem;
using tapdyn::Status;
using tapdyn::testing::column;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
RunResult one_sphere_tap(double k1, double a, double min_flight) {
  const Floor f{FloorMotion::single_tap, a, 0.05, 0.01, 10.0, 0};
  const ColumnParams p = column(1, k1, 0.9, 981.0, f);
  RunOptions o;
  o.duration = 0.12;
  o.record_samples = false;
  o.sections.min_flight = min_flight;
  const std::vector<double> y0 = resting_positions(p);
  return run(p, y0, {0.0}, o);
}
}  // namespace

TEST_CASE("section events of one sphere on a half-sine tap follow its analytic flight", "[physics]") {
  // a = 0.3 cm, tau = 0.05 s: the floor's velocity jumps to u = a pi/tau = 18.85 cm/s at t0, so a
  // hard sphere at rest leaves at v = (1 + e) u = 35.81 cm/s, peaks v^2/(2g) = 0.654 cm higher at
  // t0 + v/g and, since 2v/g = 0.0730 s > tau, lands on the resting floor at t0 + 2v/g with -v.
  const double a = 0.3, tau = 0.05, t0 = 0.01, e = 0.9, g = 981.0;
  const double v = (1.0 + e) * a * std::numbers::pi / tau;
  for (double min_flight : {0.0, 5e-4}) {
    CAPTURE(min_flight);
    const double k1 = 1e9;
    const RunResult r = one_sphere_tap(k1, a, min_flight);
    REQUIRE(r.status == Status::ok);
    REQUIRE(r.taps.size() == 1);
    const TapSection& s = r.taps.front();
    CAPTURE(s.t_takeoff, s.v_takeoff, s.t_apex, s.com_y_apex, s.t_impact, s.v_impact, s.phase_impact, s.chatters);
    const double tc = r.time_step.contact_time;
    const double rest = 0.1 - 1.0 * 0.0104719755 * g / k1;  // centre at rest: r − m g / K1
    CHECK(s.outcome == TapOutcome::flew);
    CHECK(s.chatters == 0);
    CHECK(s.took_off);
    CHECK(s.impacted);
    // Timing: the soft contact lasts t_c (9.7e-6 s at K1 = 1e9), so take-off is t_c after t0 and every
    // later event shifts by O(t_c); 3 t_c bounds it.
    CHECK_THAT(s.t_takeoff, WithinAbs(t0, 3.0 * tc));
    CHECK_THAT(s.t_apex, WithinAbs(t0 + v / g, 3.0 * tc + r.time_step.dt));
    CHECK_THAT(s.t_impact, WithinAbs(t0 + 2.0 * v / g, 3.0 * tc));
    CHECK_THAT(s.phase_impact, WithinAbs(2.0 * v / g / tau, 3.0 * tc / tau));
    // Velocities: during the contact the floor decelerates by a (pi/tau)^2 and gravity acts, so the
    // launch differs from (1 + e) u by about (1 + e)(a (pi/tau)^2 + g) t_c = 0.04 cm/s (derived bound).
    const double dv = (1.0 + e) * (a * std::pow(std::numbers::pi / tau, 2) + g) * tc;
    CHECK_THAT(s.v_takeoff, WithinAbs(v, dv));
    CHECK_THAT(s.v_impact, WithinAbs(-v, dv));
    // Height: the apex is v^2/(2g) above the take-off point, which is the rest height to O(u t_c).
    const double dy = v * dv / g + 18.85 * 3.0 * tc;
    CHECK_THAT(s.com_y_apex, WithinAbs(rest + v * v / (2.0 * g), dy));
  }
}

TEST_CASE("section events: take-off velocity converges to (1 + e) a pi / tau as K1 grows", "[physics]") {
  const double v = 1.9 * 0.3 * std::numbers::pi / 0.05;
  double previous = 1e300;
  for (double k1 : {1e7, 1e8, 1e9}) {
    const RunResult r = one_sphere_tap(k1, 0.3, 0.0);
    REQUIRE(r.taps.size() == 1);
    const double err = std::abs(r.taps.front().v_takeoff / v - 1.0);
    CAPTURE(k1, err);
    CHECK(err < previous);
    previous = err;
  }
}

TEST_CASE("section events of a 20-sphere column: one flight per tap, launched near (1 + e) a pi / tau",
          "[physics]") {
  // The measurement (DEM, N = 1..80): launch 23.3-23.8 cm/s at a = d, i.e. about (1 + e) a pi/tau
  // = 23.88 cm/s; the lowest sphere's chatter must not be taken for flights.
  const Floor f{FloorMotion::periodic, 0.2, 0.05, 0.02, 10.0, 3};
  const ColumnParams p = column(20, 1e8, 0.9, 981.0, f);
  RunOptions o;
  o.duration = 0.32;
  o.record_samples = false;
  const std::vector<double> y0 = resting_positions(p);
  const RunResult r = run(p, y0, std::vector<double>(20, 0.0), o);
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.taps.size() == 3);
  for (const auto& s : r.taps) {
    CAPTURE(s.tap, s.v_takeoff, s.t_takeoff - s.t_start, s.com_y_apex - s.com_y_start, s.v_impact, s.phase_impact,
            s.chatters);
    CHECK(s.outcome == TapOutcome::flew);
    CHECK(s.v_takeoff > 20.0);
    CHECK(s.v_takeoff < 1.9 * 0.2 * std::numbers::pi / 0.05);
    CHECK(s.v_impact < 0.0);
  }
}

TEST_CASE("section options are validated", "[unit]") {
  SectionOptions o;
  o.min_flight = -1.0;
  CHECK_THROWS_AS(validate(o), tapdyn::InvalidArgument);
  CHECK(code(TapOutcome::flew) == 0);
  CHECK(code(TapOutcome::stayed) == 1);
  CHECK(code(TapOutcome::in_flight) == 2);
  CHECK(to_string(TapOutcome::in_flight) == "in_flight");
}
