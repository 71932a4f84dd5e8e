// SPDX-License-Identifier: MIT
// Walton–Braun contacts against analytic contact mechanics (Walton & Braun, J. Rheol. 30, 949, 1986):
// restitution e = √(K1/K2), duration t_c = (π/2)√(m*/K1)(1 + e), residual overlap δ0 = (1 − e²) δmax.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dem/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/dem/contact.hpp"

using namespace tapdyn;
using namespace tapdyn::dem;
using tapdyn::testing::column;
using tapdyn::testing::contact_dt;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Walton-Braun force law: loading, unloading, reloading, reset only at geometric separation", "[unit]") {
  const double k1 = 1.0, k2 = 4.0, omr = 1.0 - k1 / k2;  // e = 0.5, δ0 = 0.75 δmax
  double dm = 0.0;
  CHECK(walton_braun_force(0.5, dm, k1, k2, omr) == 0.5);  // loading K1 δ
  CHECK(walton_braun_force(1.0, dm, k1, k2, omr) == 1.0);
  CHECK(dm == 1.0);
  CHECK_THAT(walton_braun_force(0.9, dm, k1, k2, omr), WithinRel(4.0 * (0.9 - 0.75), 1.2e-5));  // unloading K2 (δ − δ0)
  CHECK_THAT(walton_braun_force(0.8, dm, k1, k2, omr), WithinRel(0.2, 1.2e-5));
  CHECK(walton_braun_force(0.6, dm, k1, k2, omr) == 0.0);  // below δ0: clipped at zero ...
  CHECK(dm == 1.0);                                         // ... but the memory is kept
  CHECK_THAT(walton_braun_force(0.9, dm, k1, k2, omr), WithinRel(0.6, 1.2e-5));  // reloading along K2
  CHECK_THAT(walton_braun_force(1.2, dm, k1, k2, omr), WithinRel(1.2, 1.2e-5));  // past δmax: back on K1
  CHECK(walton_braun_force(0.0, dm, k1, k2, omr) == 0.0);
  CHECK(dm == 0.0);  // reset at δ <= 0
  CHECK(walton_braun_force(0.3, dm, k1, k2, omr) == 0.3);
}

namespace {
struct Bounce {
  double v_in = 0, v_out = 0, delta_max = 0, residual_overlap = 0, force_time = 0, dissipated = 0, dt = 0;
};

// A sphere thrown down at 100 cm/s (as if dropped from 5.1 cm) onto a fixed floor from a gap of
// 1e-3 cm, followed until it has left the floor. Velocities: v^(i−1/2) at the steps just before the
// geometric contact and just after the separation, corrected for gravity's impulse g·(contact time).
Bounce drop(double k1, double e, double steps_per_contact, double g = 981.0) {
  const ColumnParams p = column(1, k1, e, g);
  const double dt = contact_dt(p, steps_per_contact);
  ColumnState s = initial_state(p, {0.1 + 1e-3}, {-100.0}, dt, 0.0);
  const ColumnConstants c = constants(p);
  Bounce b;
  b.dt = dt;
  bool in = false, force_gone = false;
  long long first = -1, last = -1, force_steps = 0;
  for (long long i = 0; i < 1000000; ++i) {
    const double v_half = s.v[0];
    advance(s, c);
    const double delta = s.delta_prev[0];  // overlap at the step just computed
    if (!in && delta > 0.0) {
      in = true;
      first = i;
      b.v_in = v_half;
    }
    if (in) {
      if (s.force_prev[0] > 0.0) ++force_steps;
      else if (!force_gone && delta > 0.0) {
        force_gone = true;
        b.residual_overlap = delta;
      }
      b.delta_max = std::max(b.delta_max, delta);
      if (delta <= 0.0) {
        last = i;
        b.v_out = v_half;
        break;
      }
    }
  }
  const double contact = static_cast<double>(last - first) * dt;
  b.v_in -= p.gravity * 0.5 * dt;  // v at the contact step rather than half a step before (free fall)
  b.v_out += p.gravity * contact;  // remove gravity's impulse during the contact
  b.force_time = static_cast<double>(force_steps) * dt;
  std::vector<double> vs(1);
  b.dissipated = sample(s, c, vs).dissipated;
  return b;
}
}  // namespace

TEST_CASE("single sphere on a fixed floor: rebound ratio, contact duration, residual overlap, dissipation",
          "[physics]") {
  const double k1 = 1e9, e = 0.9;  // t_c ≈ 1e-5 s, so gravity shifts the ratio by only g t_c/v ≈ 1e-4
  const ColumnParams p = column(1, k1, e);
  const double m = p.mass(0);
  const Bounce b = drop(k1, e, 50.0);
  CAPTURE(b.v_in, b.v_out, b.delta_max, b.residual_overlap, b.force_time, b.dt);
  // Derived: the ratio's discretisation error at 50 steps per contact is measured below at ~2e-4
  // (and falls with Δt); gravity contributes < 2e-4. The issue asks for 1e-3.
  constexpr double e_tol = 1e-3;
  CHECK_THAT(-b.v_out / b.v_in, WithinAbs(e, e_tol));
  // Duration of the force pulse: (π/2)√(m/K1)(1 + e) within one step (m* = m against a wall).
  const double t_c = 0.5 * std::numbers::pi * std::sqrt(m / k1) * (1 + e);
  CHECK_THAT(b.force_time, WithinAbs(t_c, b.dt));
  // δmax = v √(m/K1); residual overlap where the force vanishes δ0 = (1 − e²) δmax, within one step of
  // motion v_out Δt (the step on which the zero is detected).
  CHECK_THAT(b.delta_max, WithinRel(-b.v_in * std::sqrt(m / k1), 1e-3));
  CHECK_THAT(b.residual_overlap, WithinAbs((1 - e * e) * b.delta_max, b.v_out * b.dt));
  // The audit's dissipation of one contact: (1 − e²) m v²/2, to O((Δt/t_c)²) (1% is generous).
  CHECK_THAT(b.dissipated, WithinRel((1 - e * e) * 0.5 * m * b.v_in * b.v_in, 1e-2));
}

TEST_CASE("single sphere: the rebound ratio converges to sqrt(K1/K2) as dt decreases", "[physics]") {
  // Without gravity, so that only the time step separates the measured ratio from √(K1/K2)
  // (with gravity it levels off at the ~1e-4 bias of g t_c / v, see the test above).
  const double e = 0.9;
  std::vector<double> err;
  for (double steps : {12.5, 25.0, 50.0, 100.0, 200.0}) {
    const Bounce b = drop(1e9, e, steps, 0.0);
    err.push_back(std::abs(-b.v_out / b.v_in - e));
    CAPTURE(steps, err.back());
  }
  CAPTURE(err[0], err[1], err[2], err[3], err[4]);
  // Assert the trend, not pinned values: four halvings of Δt reduce the error at least 4-fold, and
  // from 50 steps per contact on it stays within 1e-3.
  CHECK(err[4] < err[0] / 4);
  CHECK(err[2] < 1e-3);
  CHECK(err[3] < 1e-3);
  CHECK(err[4] < 1e-3);
}

TEST_CASE("two spheres colliding without gravity: momentum to round-off, post-collision velocities", "[physics]") {
  const double e = 0.9, v1 = 50.0, v2 = -30.0;  // lower sphere moving up, upper moving down
  const ColumnParams p = column(2, 1e7, e, 0.0);
  const double dt = contact_dt(p, 50.0);
  ColumnState s = initial_state(p, {10.0, 10.2 + 1e-3}, {v1, v2}, dt, 0.0);
  const ColumnConstants c = constants(p);
  const double m = p.mass(0);
  const double p0 = m * (s.v[0] + s.v[1]);
  double worst_drift = 0.0;
  bool touched = false;
  for (int i = 0; i < 200000; ++i) {
    advance(s, c);
    worst_drift = std::max(worst_drift, std::abs(m * (s.v[0] + s.v[1]) - p0));
    if (s.delta_prev[1] > 0.0) touched = true;
    if (touched && s.delta_prev[1] <= 0.0) break;
  }
  REQUIRE(touched);
  // Round-off: each step adds ±F Δt to both momenta (F Δt/m ≲ |v|), i.e. a few ulp of m|v| per step
  // over ~100 contact steps.
  CHECK(worst_drift <= 1e3 * std::numeric_limits<double>::epsilon() * m * (std::abs(v1) + std::abs(v2)));
  const double tol = 1e-3 * std::abs(v1 - v2);  // the restitution is resolved to 1e-3 (test above)
  CHECK_THAT(s.v[0], WithinAbs(((1 - e) * v1 + (1 + e) * v2) / 2, tol));
  CHECK_THAT(s.v[1], WithinAbs(((1 + e) * v1 + (1 - e) * v2) / 2, tol));
}

TEST_CASE("unequal spheres (per-particle diameters and densities): momentum and restitution", "[physics]") {
  // v1' = (m1 v1 + m2 v2 − m2 e (v1 − v2))/(m1 + m2), v2' = (m1 v1 + m2 v2 + m1 e (v1 − v2))/(m1 + m2).
  ColumnParams p = column(2, 1e7, 0.8, 0.0);
  p.diameters = {0.3, 0.2};
  p.densities = {2.5, 7.8};  // glass below, steel above
  const double m1 = p.mass(0), m2 = p.mass(1), e = p.restitution(), v1 = 20.0, v2 = -40.0;
  const double dt = contact_dt(p, 50.0);
  ColumnState s = initial_state(p, {10.0, 10.25 + 1e-3}, {v1, v2}, dt, 0.0);
  const ColumnConstants c = constants(p);
  const double p0 = m1 * s.v[0] + m2 * s.v[1];
  bool touched = false;
  for (int i = 0; i < 200000; ++i) {
    advance(s, c);
    if (s.delta_prev[1] > 0.0) touched = true;
    if (touched && s.delta_prev[1] <= 0.0) break;
  }
  REQUIRE(touched);
  CHECK_THAT(m1 * s.v[0] + m2 * s.v[1], WithinAbs(p0, 1e3 * std::numeric_limits<double>::epsilon() * std::abs(p0)));
  const double tol = 1e-3 * std::abs(v1 - v2);  // restitution resolved to 1e-3 at 50 steps per contact
  CHECK_THAT(s.v[0], WithinAbs((m1 * v1 + m2 * v2 - m2 * e * (v1 - v2)) / (m1 + m2), tol));
  CHECK_THAT(s.v[1], WithinAbs((m1 * v1 + m2 * v2 + m1 * e * (v1 - v2)) / (m1 + m2), tol));
}
