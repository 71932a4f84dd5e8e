// SPDX-License-Identifier: MIT
// Floor kinematics: the half-sine tap, periodic taps and vibration, evaluated analytically.
#include <cmath>
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/floor.hpp"

using namespace tapdyn;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;
// Round-off of sin/cos of arguments O(1): a few ulp, times the amplitude scale.
constexpr double kinematics_tol = 1e-13;
}  // namespace

TEST_CASE("single half-sine tap: position continuous, velocity jumps to a pi/tau at the start and back to 0 at the end",
          "[unit]") {
  Floor f{FloorMotion::single_tap, 0.2, 0.05, 0.4, 10.0, 0};
  const double w = pi / f.duration, eps = 1e-12;
  CHECK(floor_position(f, 0.0) == 0.0);
  CHECK(floor_position(f, f.start - eps) == 0.0);
  CHECK_THAT(floor_position(f, f.start + eps), WithinAbs(0.0, 1e-10));
  CHECK_THAT(floor_position(f, f.start + f.duration / 2), WithinRel(f.amplitude, kinematics_tol));
  CHECK_THAT(floor_position(f, f.start + f.duration - eps), WithinAbs(0.0, 1e-10));
  CHECK(floor_position(f, f.start + f.duration + eps) == 0.0);
  // Velocity: 0 before, a π/τ at (right limit of) the start, −a π/τ just before the end, 0 after.
  CHECK(floor_velocity(f, f.start - eps) == 0.0);
  CHECK_THAT(floor_velocity(f, f.start), WithinRel(f.amplitude * w, kinematics_tol));
  CHECK_THAT(floor_velocity(f, f.start + f.duration - eps), WithinRel(-f.amplitude * w, 1e-9));
  // At the end instant itself (binary-exact times so that t − t0 == τ): the right limit, 0.
  const Floor exact{FloorMotion::single_tap, 0.2, 0.0625, 0.25, 10.0, 0};
  CHECK(floor_velocity(exact, 0.3125) == 0.0);
  CHECK(floor_position(exact, 0.3125) == 0.0);
  CHECK_THAT(floor_velocity(exact, 0.25), WithinRel(0.2 * pi / 0.0625, kinematics_tol));
  CHECK(floor_velocity(f, f.start + f.duration + eps) == 0.0);
  // Reference values: the jump speed is a π/τ = 12.566 cm/s for a = d = 0.2 cm, τ = 0.05 s.
  CHECK_THAT(f.amplitude * w, WithinRel(12.566370614359172, 1e-15));
  CHECK(tap_start(f, 0) == f.start);
  CHECK(tap_start(f, 1) < 0.0);
}

TEST_CASE("periodic taps repeat every 1/f and stop after n_taps; vibration is a sin(2 pi f (t - t0))", "[unit]") {
  Floor f{FloorMotion::periodic, 0.15, 0.05, 0.4, 10.0, 3};
  for (long long n = 0; n < 3; ++n) {
    const double t0 = 0.4 + 0.1 * static_cast<double>(n);
    CHECK_THAT(tap_start(f, n), WithinAbs(t0, 1e-15));
    CHECK_THAT(floor_position(f, t0 + 0.025), WithinRel(0.15, 1e-9));
    CHECK_THAT(floor_position(f, t0 + 0.07), WithinAbs(0.0, 0.0));  // between taps the floor rests
    CHECK_THAT(floor_velocity(f, t0 + 1e-12), WithinRel(0.15 * pi / 0.05, 1e-9));
  }
  CHECK(tap_start(f, 3) < 0.0);
  CHECK(floor_position(f, 0.725) == 0.0);  // a fourth tap would be at its top here
  Floor v{FloorMotion::vibration, 0.1, 0.05, 0.0, 5.0, 0};
  CHECK_THAT(floor_position(v, 0.05), WithinRel(0.1, 1e-12));
  CHECK_THAT(floor_velocity(v, 0.0), WithinRel(0.1 * 2 * pi * 5.0, 1e-15));
}

TEST_CASE("floor validation names the field", "[unit]") {
  Floor f{FloorMotion::single_tap, 0.2, 0.05, 0.0, 10.0, 0};
  CHECK_NOTHROW(validate(f));
  Floor bad = f;
  bad.duration = 0.0;
  CHECK_THROWS_WITH(validate(bad), Contains("duration = 0"));
  bad = f;
  bad.start = -0.1;
  CHECK_THROWS_WITH(validate(bad), Contains("before t = 0"));
  bad = f;
  bad.motion = FloorMotion::periodic;
  bad.frequency = 30.0;  // τ = 0.05 s > 1/f
  CHECK_THROWS_WITH(validate(bad), Contains("1/frequency"));
  CHECK_THROWS_AS(parse_floor_motion("tapp", "floor"), tapdyn::InvalidArgument);
  CHECK(parse_floor_motion("periodic", "floor") == FloorMotion::periodic);
}
