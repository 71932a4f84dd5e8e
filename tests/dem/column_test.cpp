// SPDX-License-Identifier: MIT
// Columns: statics, the energy audit, stiffness independence, the hard-sphere limit of a tap,
// the overlap guard, the time-step rule and the per-tap records.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "dem/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"

using namespace tapdyn;
using namespace tapdyn::dem;
using tapdyn::Status;
using tapdyn::testing::column;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Floor single_tap(double a, double t0) { return Floor{FloorMotion::single_tap, a, 0.05, t0, 10.0, 0}; }

double max_com(const RunResult& r) {
  double m = -1e300;
  for (const auto& s : r.samples) m = std::max(m, s.com_y);
  return m;
}
}  // namespace

TEST_CASE("static column on the loading branch: the contact under k spheres carries k m g", "[physics]") {
  const long long n = 20;
  const ColumnParams p = column(n, 1e7, 0.9);
  const double m = p.mass(0), g = p.gravity;
  const std::vector<double> y0 = resting_positions(p);
  RunOptions o;
  o.duration = 0.2;
  o.record_taps = false;
  const RunResult r = run(p, y0, std::vector<double>(y0.size(), 0.0), o);
  REQUIRE(r.status == Status::ok);
  const ColumnState& s = r.final_state;
  double worst_rel = 0.0, worst_v = 0.0;
  for (long long c = 0; c < n; ++c) {
    const auto i = static_cast<std::size_t>(c);
    const double below = c == 0 ? 0.0 : s.y[i - 1] + 0.1;
    const double delta = below + 0.1 - s.y[i];
    const double expected = static_cast<double>(n - c) * m * g / p.k1;  // k = n − c spheres above
    worst_rel = std::max(worst_rel, std::abs(delta / expected - 1.0));
    worst_v = std::max(worst_v, std::abs(s.v[i]));
  }
  CAPTURE(worst_rel, worst_v, r.steps);
  // Round-off: the top overlap (m g/K1 ≈ 1e-6 cm) is a difference of positions ~4 cm whose ulp is
  // 8.9e-16 cm, i.e. ~1e-9 relative per rounding. Empirical: 5.0e-9 measured 2026-12-13 (ci build,
  // x86-64, 1.5e5 steps); 5e-8 is a 10× margin.
  CHECK(worst_rel < 5e-8);
  CHECK(worst_v < 1e-9);  // cm/s; the column stays at rest
}

TEST_CASE("energy audit on a tapped column closes to 1e-6 of the initial energy", "[physics]") {
  const ColumnParams p = column(20, 1e7, 0.9, 981.0, single_tap(0.2, 0.01));
  const std::vector<double> y0 = resting_positions(p);
  RunOptions o;
  o.duration = 0.2;
  o.output_interval = 2e-4;
  const RunResult r = run(p, y0, std::vector<double>(y0.size(), 0.0), o);
  REQUIRE(r.status == Status::ok);
  double worst = 0.0, worst_sync = 0.0, min_diss = 0.0;
  for (const auto& s : r.samples) {
    worst = std::max(worst, std::abs(s.residual));
    worst_sync = std::max(worst_sync, std::abs(s.residual_sync));
    min_diss = std::min(min_diss, s.dissipated);
    CHECK(s.elastic >= 0.0);
  }
  const double e0 = r.initial_energy;
  const Sample& last = r.samples.back();
  CAPTURE(worst / e0, worst_sync / e0, last.floor_work / e0, last.dissipated / e0, min_diss / e0);
  // The leapfrog audit is an identity (docs/dem.md): the residual is round-off of sums of ~1e5 terms.
  CHECK(worst <= 1e-6 * e0);
  // Stronger, the identity itself: 1e-10 of E0 (measured ~1e-13).
  CHECK(worst <= 1e-10 * e0);
  // The floor did work and the contacts dissipated it; dissipation never goes (meaningfully) negative.
  CHECK(last.floor_work > 0.0);
  CHECK(last.dissipated > 0.5 * last.floor_work);
  CHECK(min_diss > -1e-9 * e0);
}

TEST_CASE("the audit identity holds for every floor motion", "[physics]") {
  const Floor floors[] = {Floor{FloorMotion::periodic, 0.15, 0.05, 0.013, 10.0, 0},
                          Floor{FloorMotion::vibration, 0.05, 0.05, 0.0, 25.0, 0}};
  for (const Floor& f : floors) {
    CAPTURE(to_string(f.motion));
    const ColumnParams p = column(5, 1e7, 0.9, 981.0, f);
    const std::vector<double> y0 = resting_positions(p);
    RunOptions o;
    o.duration = 0.25;
    const RunResult r = run(p, y0, std::vector<double>(5, 0.0), o);
    REQUIRE(r.status == Status::ok);
    double worst = 0.0;
    for (const auto& s : r.samples) worst = std::max(worst, std::abs(s.residual));
    CAPTURE(worst / r.initial_energy, r.samples.back().floor_work / r.initial_energy);
    CHECK(worst <= 1e-10 * r.initial_energy);  // an identity of the scheme; round-off is ~1e-13
    CHECK(r.samples.back().floor_work > 0.0);
  }
}

TEST_CASE("centre of mass rise after one tap changes < 2% when K1 is multiplied by 10 at fixed e", "[physics]") {
  std::vector<double> rise;
  for (double k1 : {1e8, 1e9}) {  // the cases' K1 and ten times it
    const ColumnParams p = column(20, k1, 0.9, 981.0, single_tap(0.2, 0.0));
    const std::vector<double> y0 = resting_positions(p);
    RunOptions o;
    o.duration = 0.12;  // the apex is at ≈ 0.04 s, the column is down again by ≈ 0.09 s
    o.output_interval = 1e-4;
    o.trial_duration = 0.12;
    const RunResult r = run(p, y0, std::vector<double>(y0.size(), 0.0), o);
    REQUIRE(r.status == Status::ok);
    rise.push_back(max_com(r) - r.samples.front().com_y);
  }
  CAPTURE(rise[0], rise[1]);
  CHECK(rise[0] > 0.05);  // a real rise (cm)
  // The rise converges like K1^(-1/2) (docs/dem.md: 0.2968, 0.2875, 0.2844 cm at K1 = 1e7, 1e8, 1e9,
  // independent of Δt); from K1 = 1e8 on a decade changes it by ~1.1%, below the 2%.
  CHECK_THAT(rise[0], WithinRel(rise[1], 0.02));
}

TEST_CASE("single ball on a half-sine tap approaches the hard-sphere launch at (1 + e) a pi / tau as K1 grows",
          "[physics]") {
  const double a = 0.2, tau = 0.05, e = 0.9, g = 981.0;
  const double launch = (1 + e) * a * std::numbers::pi / tau;
  const double apex = launch * launch / (2 * g);  // 0.2907 cm above the resting height
  std::vector<double> err;
  for (double k1 : {1e7, 1e8, 1e9, 1e10}) {
    const ColumnParams p = column(1, k1, e, g, single_tap(a, 0.0));
    const std::vector<double> y0 = resting_positions(p);
    RunOptions o;
    o.duration = 0.03;  // the hard-sphere apex is at (1 + e) a π/(τ g) = 0.0243 s, before any new contact
    o.output_interval = 1e-5;
    const RunResult r = run(p, y0, {0.0}, o);
    REQUIRE(r.status == Status::ok);
    err.push_back(std::abs((max_com(r) - y0[0]) / apex - 1.0));
    CAPTURE(k1, err.back());
  }
  CAPTURE(err[0], err[1], err[2], err[3]);
  // The soft contact lasts t_c ∝ K1^(−1/2) while the floor decelerates: the error is O(t_c/τ)
  // and must fall with K1; at K1 = 1e10 (t_c ≈ 3e-6 s) it is below 1e-3.
  CHECK(err[1] < err[0]);
  CHECK(err[2] < err[1]);
  CHECK(err[3] < err[2]);
  CHECK(err[3] < 1e-3);
}

TEST_CASE("overlap guard: a too-soft contact stops the run with a status naming time, contact and overlap",
          "[unit]") {
  const ColumnParams p = column(5, 1e4, 0.9, 981.0, single_tap(0.2, 0.0));
  const std::vector<double> y0 = resting_positions(p, 1e-3);
  RunOptions o;
  o.duration = 0.05;
  o.dt = 1e-6;
  const RunResult r = run(p, y0, std::vector<double>(5, 0.0), o);
  CHECK(r.status == Status::overlap_exceeded);
  CHECK_THAT(r.message, Contains("at t = ") && Contains("overlap") && Contains("limit 0.002 cm"));
  CHECK_THAT(r.message, Contains("floor-sphere 1") || Contains("spheres "));
  o.dt = 0.0;  // the time-step rule cannot fix a soft K1 either
  const RunResult rule = run(p, y0, std::vector<double>(5, 0.0), o);
  CHECK(rule.status == Status::overlap_exceeded);
  CHECK_THAT(rule.message, Contains("K1 is too soft"));
  CHECK(rule.time_step.refinements == o.max_refinements);
}

TEST_CASE("time-step rule: a fixed fraction of the paper's estimate, contact >= 50 steps, overlap within 1%",
          "[unit]") {
  const ColumnParams p = column(20, 1e7, 0.9, 981.0, single_tap(0.2, 0.0));
  const std::vector<double> y0 = resting_positions(p);
  RunOptions o;
  o.duration = 0.06;
  const TimeStepChoice c = choose_time_step(p, y0, std::vector<double>(20, 0.0), o);
  REQUIRE(c.status == Status::ok);
  const double m = p.mass(0);
  CHECK_THAT(c.dt_paper, WithinRel(0.9 * std::sqrt(2.5 * std::numbers::pi * 0.008 / (12 * 1e7)), 1e-14));
  CHECK_THAT(c.contact_time, WithinRel(0.5 * std::numbers::pi * std::sqrt(m / 2 / 1e7) * 1.9, 1e-14));
  CHECK(c.contact_time / c.dt >= 50.0 - 1e-9);
  CHECK(c.worst_overlap > 0.0);
  CHECK(c.worst_overlap <= 0.01 * 0.2);
}

TEST_CASE("initial state validation: overlapping or unordered positions, bad dt", "[unit]") {
  const ColumnParams p = column(2, 1e7, 0.9);
  CHECK_THROWS_WITH(initial_state(p, {0.1, 0.2}, {0, 0}, 1e-6, 0.002), Contains("initial positions overlap"));
  CHECK_THROWS_WITH(initial_state(p, {0.3, 0.1}, {0, 0}, 1e-6, 0.002), Contains("not increasing"));
  CHECK_THROWS_WITH(initial_state(p, {0.1, 0.3}, {0, 0}, 0.0, 0.002), Contains("dt = 0"));
  CHECK_THROWS_WITH(resting_positions(p, -0.01), Contains("overlap"));
  ColumnParams bad = p;
  bad.k2 = bad.k1;
  CHECK_THROWS_WITH(validate(bad), Contains("k2") && Contains("must be > k1"));
  bad = p;
  bad.diameters[1] = -0.2;
  CHECK_THROWS_WITH(validate(bad), Contains("diameters[1] = -0.2"));
  bad = p;
  bad.densities[0] = 0.0;
  CHECK_THROWS_WITH(validate(bad), Contains("densities[0] = 0"));
}

TEST_CASE("periodic taps: one section record per tap, at its start, each a flight that lands before the next tap",
          "[physics]") {
  Floor f{FloorMotion::periodic, 0.15, 0.05, 0.05, 10.0, 5};
  const ColumnParams p = column(5, 1e7, 0.9, 981.0, f);
  const std::vector<double> y0 = resting_positions(p);
  RunOptions o;
  o.duration = 0.56;
  const RunResult r = run(p, y0, std::vector<double>(5, 0.0), o);
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.taps.size() == 5);  // taps at 0.05, 0.15, …, 0.45 s
  for (const auto& t : r.taps) {
    CAPTURE(t.tap, t.t_start, t.com_y_start, t.com_y_apex, t.t_takeoff, t.t_impact, t.phase_impact, t.v_impact);
    CHECK_THAT(t.t_start, WithinAbs(0.05 + 0.1 * static_cast<double>(t.tap), r.time_step.dt));
    CHECK(t.outcome == TapOutcome::flew);
    CHECK(t.took_off);
    CHECK(t.impacted);
    CHECK(t.t_takeoff >= t.t_start);
    CHECK(t.t_apex > t.t_takeoff);
    CHECK(t.t_impact > t.t_apex);
    CHECK(t.phase_impact > 0.0);
    CHECK(t.phase_impact < 1.0);
    // a = 0.15 cm: the floor's deceleration a (pi/tau)^2 = 592 cm/s^2 < g, so the rising floor catches
    // the column (com still rising, v_impact > 0): an impact is an approach, v_com < floor velocity.
    CHECK(t.v_impact < t.floor_v_impact);
    CHECK(t.v_takeoff > 0.0);
    CHECK(t.com_y_apex > t.com_y_start + 0.05);
  }
}
