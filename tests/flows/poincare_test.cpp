// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "support/catch.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace tapdyn;
using namespace tapdyn::flows;

namespace {
/// Damped rotation ẋ = −λx − ωy, ẏ = ωx − λy: x + iy = e^{(−λ + iω)t}(x0 + iy0).
struct DampedRotation {
  using State = Eigen::Vector2d;
  double lambda = 0.1, omega = 1.3;
  void operator()(const State& s, State& d, double) const {
    d(0) = -lambda * s(0) - omega * s(1);
    d(1) = omega * s(0) - lambda * s(1);
  }
};
/// (s, y) with ṡ = 1, ẏ = 2(s − 1): from (0, 1), y = (t − 1)². Polynomial of degree 2 in t,
/// so dopri5 (and its order-4 dense output) is exact and accepts any step.
struct Parabola {
  using State = Eigen::Vector2d;
  void operator()(const State& s, State& d, double) const {
    d(0) = 1.0;
    d(1) = 2.0 * (s(0) - 1.0);
  }
};
static_assert(iterated_map<PoincareMap<Lorenz>>);
static_assert(iterated_map<StroboscopicMap<Duffing>>);
}  // namespace

TEST_CASE("Lorenz section z = rho - 1: every point lies on the plane", "[physics]") {
  const Lorenz f{};
  for (Method m : {Method::dopri5, Method::rkf78}) {
    const PoincareMap<Lorenz> p(f, Lorenz::State(0, 0, 1), f.rho - 1.0,
                                {.integrator = {.method = m, .atol = 1e-10, .rtol = 1e-10}});
    Lorenz::State x(1.0, 1.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      x = p(x);
      REQUIRE(x.allFinite());
      worst = std::max(worst, std::abs(x(2) - (f.rho - 1.0)));
    }
    CAPTURE(to_string(m), worst);
    // Issue requirement 1e-10: the root is located on the continuous extension itself, so
    // the residual is the Brent stop (1e-12 in t) times |ż| plus round-off of |z| ≈ 27.
    CHECK(worst <= 1e-10);
  }
}

TEST_CASE("section residual does not grow with the absolute time", "[physics]") {
  // The Lorenz flow is autonomous, so an orbit started at t0 = 1e6 is the orbit started at 0.
  // With the search in absolute time the residual would be |ż|·ulp(1e6) ≈ 100 × 1.2e-10
  // ≈ 1e-8 (measured 2.4e-10 already at t ≈ 8000); in local time it stays at the t0 = 0 level.
  const Lorenz f{};
  const PoincareMap<Lorenz> p(f, Lorenz::State(0, 0, 1), f.rho - 1.0);
  Lorenz::State x(1.0, 1.0, 1.0);
  double t = 1e6, worst = 0.0;
  for (int i = 0; i < 100; ++i) {
    const Crossing c = p.next(x, t);
    REQUIRE(c.status == Status::ok);
    REQUIRE(c.time > t);
    worst = std::max(worst, std::abs(c.state(2) - (f.rho - 1.0)));
    x = c.state;
    t = c.time;
  }
  CAPTURE(worst);
  CHECK(worst <= 1e-10);  // the bound, now independent of t
  // And the same orbit from t0 = 0 gives the same points (the shift only relabels time):
  // equal to the integrator's rounding, since f does not depend on t.
  Lorenz::State y(1.0, 1.0, 1.0);
  const Crossing a = p.next(y, 0.0), b = p.next(y, 1e6);
  // f ignores t, so the local-time search takes bit-identical steps from either start.
  CHECK(a.state == b.state);
  CHECK_THAT(b.time - 1e6, WithinAbs(a.time, 1e-9));  // ulp(1e6) = 1.2e-10
}

TEST_CASE("Henon's trick: points on the plane by construction, same crossings as Brent", "[physics]") {
  const Lorenz f{};
  for (Method m : {Method::dopri5, Method::rkf78}) {
    SectionOptions brent{.integrator = {.method = m, .atol = 1e-11, .rtol = 1e-11}};
    SectionOptions henon = brent;
    henon.henon = true;
    const PoincareMap<Lorenz> pb(f, Lorenz::State(0, 0, 1), f.rho - 1.0, brent);
    const PoincareMap<Lorenz> ph(f, Lorenz::State(0, 0, 1), f.rho - 1.0, henon);
    Lorenz::State x(1.0, 1.0, 1.0);
    x = pb(x);
    double worst_plane = 0.0, worst_diff = 0.0, worst_time = 0.0;
    for (int i = 0; i < 50; ++i) {  // one-step images of the same points: no chaotic divergence
      const Crossing a = pb.next(x, 0.0), b = ph.next(x, 0.0);
      REQUIRE(a.status == Status::ok);
      REQUIRE(b.status == Status::ok);
      CHECK(b.direction == a.direction);
      worst_plane = std::max(worst_plane, std::abs(b.state(2) - (f.rho - 1.0)));
      worst_diff = std::max(worst_diff, (a.state - b.state).cwiseAbs().maxCoeff());
      worst_time = std::max(worst_time, std::abs(a.time - b.time));
      x = a.state;
    }
    CAPTURE(to_string(m), worst_plane, worst_diff, worst_time);
    // Every RK stage keeps n·x − u, so the residual is round-off of z ≈ 27 (ulp 3.6e-15) over
    // a few dozen stage sums: 1e-13.
    CHECK(worst_plane <= 1e-13);
    // Both locate the same crossing; they differ by the integrator's error on the last piece
    // (tolerance 1e-11 per step, amplified by the return map: one-step image errors of dopri5 at
    // 1e-11 are ~2e-9 max, docs/performance.md) and, for dopri5, the interpolant's error.
    CHECK(worst_diff <= 1e-7);
    CHECK(worst_time <= 1e-8);
  }
}

TEST_CASE("Henon's trick on a downward crossing (u integrated backwards) matches Brent", "[physics]") {
  // Direction negative: the bracket starts above the plane (g > 0), so u runs from g down to 0.
  const Lorenz f{};
  SectionOptions brent{.integrator = {.method = Method::rkf78, .atol = 1e-12, .rtol = 1e-12},
                       .direction = Direction::negative};
  SectionOptions henon = brent;
  henon.henon = true;
  const PoincareMap<Lorenz> pb(f, Lorenz::State(0, 0, 1), f.rho - 1.0, brent);
  const PoincareMap<Lorenz> ph(f, Lorenz::State(0, 0, 1), f.rho - 1.0, henon);
  Lorenz::State x = pb(Lorenz::State(1.0, 1.0, 1.0));
  for (int i = 0; i < 20; ++i) {
    const Crossing a = pb.next(x, 0.0), b = ph.next(x, 0.0);
    REQUIRE(a.status == Status::ok);
    REQUIRE(b.status == Status::ok);
    CHECK(b.direction == -1);
    CHECK(std::abs(b.state(2) - (f.rho - 1.0)) <= 1e-13);  // on the plane by construction
    CHECK((a.state - b.state).cwiseAbs().maxCoeff() <= 1e-8);  // rkf78 at 1e-12: image errors ~1e-11
    x = a.state;
  }
}

TEST_CASE("Henon's trick: crossing times of the linear flow match the closed form", "[physics]") {
  const DampedRotation f{};
  const PoincareMap<DampedRotation> p(f, DampedRotation::State(0, 1), 0.0,
                                      {.integrator = {.method = Method::rkf78, .atol = 1e-14, .rtol = 1e-13},
                                       .henon = true});
  DampedRotation::State x(1.0, 0.0);
  double t = 0.0;
  for (int k = 1; k <= 5; ++k) {
    const Crossing c = p.next(x, t);
    REQUIRE(c.status == Status::ok);
    const double tk = 2.0 * std::numbers::pi * k / f.omega;
    CAPTURE(k, c.time - tk);
    CHECK_THAT(c.time, WithinAbs(tk, 1e-10));  // the bound, as for Brent
    CHECK_THAT(c.state(0), WithinAbs(std::exp(-f.lambda * tk), 1e-10));
    CHECK(std::abs(c.state(1)) <= 1e-15);  // on the plane y = 0 by construction
    x = c.state;
    t = c.time;
  }
}

TEST_CASE("linear flow: crossing times and states match the closed form", "[physics]") {
  const DampedRotation f{};
  for (Method m : {Method::dopri5, Method::rkf78}) {
    const PoincareMap<DampedRotation> p(f, DampedRotation::State(0, 1), 0.0,
                                        {.integrator = {.method = m, .atol = 1e-14, .rtol = 1e-13}});
    DampedRotation::State x(1.0, 0.0);
    double t = 0.0;
    for (int k = 1; k <= 5; ++k) {
      const Crossing c = p.next(x, t);
      REQUIRE(c.status == Status::ok);
      const double tk = 2.0 * std::numbers::pi * k / f.omega;  // θ = ωt = 2πk, y increasing
      CAPTURE(to_string(m), k, c.time - tk);
      // Issue requirement 1e-10; local tolerances 1e-13 over ~100 steps per revolution.
      CHECK_THAT(c.time, WithinAbs(tk, 1e-10));
      CHECK_THAT(c.state(0), WithinAbs(std::exp(-f.lambda * tk), 1e-10));
      CHECK(c.direction == 1);
      x = c.state;
      t = c.time;
    }
  }
}

TEST_CASE("Henon's trick falls back to Brent where the orbit turns inside the bracket", "[unit]") {
  // From (0.6, 0.16) on y = (s − 1)², one dopri5 step [0.6, 2.6] (exact for this quadratic flow)
  // brackets the upward crossing of y = 0.25 at s = 1.5, but at the bracket's start ẏ = −0.8:
  // the orbit moves away from the plane first, so u = y − 0.25 is no coordinate there and
  // Hénon's integration in u cannot reach the root. The locator must fall back to Brent.
  const IntegratorOptions coarse{.initial_dt = 2.0, .max_dt = 2.0};
  SectionOptions o{.integrator = coarse, .direction = Direction::positive, .max_time = 2.5, .interior_samples = 0};
  o.henon = true;
  const PoincareMap<Parabola> up(Parabola{}, Parabola::State(0, 1), 0.25, o);
  const Crossing c = up.next(Parabola::State(0.6, 0.16), 0.0);
  REQUIRE(c.status == Status::ok);
  CHECK(c.direction == 1);
  CHECK_THAT(c.time, WithinAbs(0.9, 1e-12));       // s = 1.5; the interpolant is exact, Brent to 1e-12
  CHECK_THAT(c.state(1), WithinAbs(0.25, 1e-12));
  // A crossing past max_time is not reported, with Hénon's trick as with Brent.
  SectionOptions short_o = o;
  short_o.max_time = 0.8;
  short_o.integrator.method = Method::dopri5;
  const Crossing late = PoincareMap<Parabola>(Parabola{}, Parabola::State(0, 1), 0.25, short_o).next(Parabola::State(0.6, 0.16));
  CHECK(late.status == Status::non_finite);
  CHECK(late.timed_out);
}

TEST_CASE("two crossings inside one coarse step are both found", "[unit]") {
  // One dopri5 step [0, 2.5] holds both roots of (t − 1)² = 0.3; g > 0 at both ends.
  const IntegratorOptions coarse{.initial_dt = 2.5, .max_dt = 2.5};
  const Parabola::State x0(0.0, 1.0);
  const double r = std::sqrt(0.3);
  const PoincareMap<Parabola> down(Parabola{}, Parabola::State(0, 1), 0.3,
                                   {.integrator = coarse, .direction = Direction::negative, .max_time = 2.4});
  const PoincareMap<Parabola> up(Parabola{}, Parabola::State(0, 1), 0.3,
                                 {.integrator = coarse, .direction = Direction::positive, .max_time = 2.4});
  const Crossing cd = down.next(x0), cu = up.next(x0);
  REQUIRE(cd.status == Status::ok);
  REQUIRE(cu.status == Status::ok);
  // Exact interpolant: only the Brent stop (1e-12 relative) remains.
  CHECK_THAT(cd.time, WithinAbs(1.0 - r, 1e-11));
  CHECK_THAT(cu.time, WithinAbs(1.0 + r, 1e-11));
  // Without interior checks the dip is invisible at the step's ends: no crossing.
  const PoincareMap<Parabola> blind(Parabola{}, Parabola::State(0, 1), 0.3,
                                    {.integrator = coarse, .max_time = 2.4, .interior_samples = 0});
  CHECK(blind.next(x0).status == Status::non_finite);
}

TEST_CASE("section never reached: non-finite image", "[unit]") {
  const PoincareMap<DampedRotation> p(DampedRotation{}, DampedRotation::State(1, 0), 5.0, {.max_time = 50.0});
  const Crossing c = p.next(DampedRotation::State(1.0, 0.0));
  CHECK(c.status == Status::non_finite);
  CHECK_FALSE(p(DampedRotation::State(1.0, 0.0)).allFinite());
}

TEST_CASE("Henon-Heiles E = 1/8: a regular orbit's section lies on a closed curve", "[physics]") {
  const HenonHeiles f{};
  HenonHeiles::State x(0.0, 0.2, 0.0, 0.0);  // x = 0, y = 0.2, py = 0, px > 0 from H = 1/8
  x(2) = std::sqrt(2.0 * (0.125 - HenonHeiles::energy(x)));
  const PoincareMap<HenonHeiles> p(f, HenonHeiles::State(1, 0, 0, 0), 0.0,
                                   {.integrator = {.atol = 1e-12, .rtol = 1e-12}});
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) {
    x = p(x);
    REQUIRE(x.allFinite());
    // Derived: local errors 1e-12 over ~300 × 100 steps; observed ≲ 1e-10 (2026-12, GCC 12).
    REQUIRE_THAT(HenonHeiles::energy(x), WithinAbs(0.125, 1e-8));
    REQUIRE(std::abs(x(0)) <= 1e-10);
    pts.emplace_back(x(1), x(3));
  }
  // A closed invariant curve around its centroid: sorted by angle, the radius changes
  // smoothly and the angles cover the circle without a large gap.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& q : pts) c += q / static_cast<double>(pts.size());
  std::vector<std::pair<double, double>> polar;
  for (const auto& q : pts) polar.emplace_back(std::atan2(q(1) - c(1), q(0) - c(0)), (q - c).norm());
  std::sort(polar.begin(), polar.end());
  double max_gap = polar.front().first + 2 * std::numbers::pi - polar.back().first, max_jump = 0.0, mean_r = 0.0;
  for (std::size_t i = 0; i < polar.size(); ++i) {
    mean_r += polar[i].second / static_cast<double>(polar.size());
    if (i == 0) continue;
    max_gap = std::max(max_gap, polar[i].first - polar[i - 1].first);
    max_jump = std::max(max_jump, std::abs(polar[i].second - polar[i - 1].second));
  }
  CAPTURE(max_gap, max_jump, mean_r);
  // Empirical: 300 points on a smooth curve give angle gaps ~ 2π/300 and radius jumps ~1%
  // of the radius; a chaotic orbit fills an area with jumps comparable to the radius.
  CHECK(max_gap < 0.3);
  CHECK(max_jump < 0.1 * mean_r);
}

TEST_CASE("stroboscopic map of the Duffing oscillator: one forcing period per iterate", "[unit]") {
  const Duffing f{.delta = 0.0, .alpha = 1.0, .beta = 0.0, .gamma = 0.0, .omega = 1.0};
  // Undamped linear oscillator with period 2π = forcing period: the map is the identity.
  const StroboscopicMap<Duffing> s(f, 0.5, {.atol = 1e-12, .rtol = 1e-12});
  const Duffing::State x(0.3, -0.2);
  CHECK(((s(x) - x).cwiseAbs().maxCoeff()) < 1e-9);
}
