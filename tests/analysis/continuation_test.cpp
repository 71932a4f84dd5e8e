// SPDX-License-Identifier: MIT
// Continuation against exact bifurcation values and published ones.
#include <numbers>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/analysis/continuation.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"

using namespace tapdyn;
using namespace tapdyn::analysis;
using namespace tapdyn::maps;
using Catch::Matchers::WithinAbs;
constexpr double pi = std::numbers::pi;

namespace {
std::vector<double> located(const ContinuationResult& r, EventType type, int period = 0) {
  std::vector<double> out;
  for (const auto& e : r.events)
    if (e.type == type && (period == 0 || e.period == period)) out.push_back(e.parameter);
  return out;
}
}  // namespace

TEST_CASE("logistic cascade: flips r1..r4 and the Feigenbaum ratio", "[physics]") {
  const auto fam = [](double r) { return LogisticMap{.r = r}; };
  const auto res = continue_orbit(fam, LogisticMap::State(0.6), 2.8, 2.8, 3.5699, {.max_period = 64});
  REQUIRE(res.status == Status::ok);
  // Exact r1 = 3, r2 = 1 + √6; r3, r4 to their 10 published digits (reference-values.md).
  // 1e-7 is the tolerance; the location itself is good to ~1e-11 (locate_tolerance).
  const std::vector<double> want{3.0, reference::logistic_r2, reference::logistic_r3, reference::logistic_r4};
  REQUIRE(res.cascade.size() >= 7);  // periods 1, 2, …, 64
  for (std::size_t k = 0; k < want.size(); ++k) {
    CAPTURE(k);
    CHECK_THAT(res.cascade[k], WithinAbs(want[k], 1e-7));
  }
  CHECK_THAT(res.cascade[4], WithinAbs(reference::logistic_r5, 1e-9));  // r5 (reference-values.md, 10 digits)
  CHECK_THAT(res.cascade[5], WithinAbs(reference::logistic_r6, 1e-9));  // r6
  // Successive ratios approach δ = 4.6692016 (Feigenbaum 1978); the ratio from flips 5–7
  // differs from δ by O(δ^-2) ≈ 5e-4 in theory, within the 2e-3.
  REQUIRE(!res.feigenbaum.empty());
  CHECK_THAT(res.feigenbaum.back(), WithinAbs(reference::feigenbaum_delta, 2e-3));
}

TEST_CASE("Henon fixed point: fold at -(1-b)^2/4 and flip at 3(1-b)^2/4", "[physics]") {
  const double b = 0.3;
  const auto fam = [b](double a) { return HenonMap{.a = a, .b = b}; };
  const double a0 = 0.2;
  const double x0 = (-(1 - b) + std::sqrt((1 - b) * (1 - b) + 4 * a0)) / (2 * a0);
  const auto down = continue_orbit(fam, HenonMap::State(x0, b * x0), a0, -0.5, 1.0, {.direction = -1});
  const auto lp = located(down, EventType::fold);
  REQUIRE(lp.size() == 1);
  CHECK_THAT(lp[0], WithinAbs(-(1 - b) * (1 - b) / 4, 1e-8));  // exact; located to ~1e-11
  const auto up = continue_orbit(fam, HenonMap::State(x0, b * x0), a0, -0.5, 1.0, {.direction = 1});
  const auto pd = located(up, EventType::flip);
  REQUIRE(pd.size() == 1);
  CHECK_THAT(pd[0], WithinAbs(3 * (1 - b) * (1 - b) / 4, 1e-8));
  CHECK(up.branches.front().points.front().stability == Stability::sink);
  CHECK(up.branches.front().points.back().stability == Stability::saddle);
}

TEST_CASE("Holmes n = 1 orbit: fold at 2 pi (1 - alpha) and flip at the upper threshold", "[physics]") {
  for (double alpha : {0.5, 0.8}) {
    CAPTURE(alpha);
    const auto fam = [alpha](double g) { return HolmesMap{.alpha = alpha, .gamma = g}; };
    const double lo = reference::holmes_sink_lower(alpha, 1), hi = reference::holmes_sink_upper(alpha, 1);
    const double g0 = 0.5 * (lo + hi);
    const HolmesMap::State x0(2 * pi - std::acos(-2 * pi * (1 - alpha) / g0), 2 * pi);
    const auto down = continue_orbit(fam, x0, g0, 0.5 * lo, 1.5 * hi, {.direction = -1});
    const auto lp = located(down, EventType::fold);
    REQUIRE(lp.size() == 1);
    CHECK_THAT(lp[0], WithinAbs(lo, 1e-8));  // exact (multiplier +1 at φ = π)
    const auto up = continue_orbit(fam, x0, g0, 0.5 * lo, 1.5 * hi, {.direction = 1});
    const auto pd = located(up, EventType::flip, 1);
    REQUIRE(pd.size() == 1);
    CHECK_THAT(pd[0], WithinAbs(hi, 1e-8));  // exact (trace = −(1 + α))
  }
}

TEST_CASE("standard map: (pi, 0) is elliptic for 0 < K < 4 and flips at K = 4", "[physics]") {
  const auto fam = [](double k) { return StandardMap{.k = k}; };
  const auto res = continue_orbit(fam, StandardMap::State(pi, 0.0), 0.5, 0.5, 5.0);
  const auto pd = located(res, EventType::flip);
  REQUIRE(pd.size() == 1);
  CHECK_THAT(pd[0], WithinAbs(4.0, 1e-8));
  CHECK(located(res, EventType::neimark_sacker).empty());  // det J = 1: ψ_NS ≡ 0 is not an NS point
  for (const auto& p : res.branches.front().points) {
    CAPTURE(p.parameter);
    if (p.parameter < 3.99) {
      CHECK(p.stability == Stability::neutral);
      CHECK(std::abs(p.multipliers(0).imag()) > 0);  // elliptic: a complex pair on the unit circle
    }
    if (p.parameter > 4.01) CHECK(p.stability == Stability::saddle);
  }
}

TEST_CASE("delayed logistic map: Neimark-Sacker at r = 2", "[physics]") {
  const auto fam = [](double r) { return DelayedLogisticMap{.r = r}; };
  const double r0 = 1.5, x = 1 - 1 / r0;
  const auto res = continue_orbit(fam, DelayedLogisticMap::State(x, x), r0, 1.5, 2.5);
  const auto ns = located(res, EventType::neimark_sacker);
  REQUIRE(ns.size() == 1);
  CHECK_THAT(ns[0], WithinAbs(2.0, 1e-8));  // exact: det J = r − 1 = 1 with a complex pair
}

TEST_CASE("com-map: the tap-window fixed point ends in a border collision", "[physics]") {
  // Fixed point v = P, cos θ* = (1 − ρ)P/γ: θ* reaches the window edge θ = 0 at γ = (1 − ρ)P,
  // where W jumps; that is a border collision, not a smooth fold.
  const double rho = 0.9, period = 2 * pi;
  const auto fam = [&](double g) { return ComMap{.rho = rho, .gamma = g, .period = period}; };
  const double g0 = 3.0;
  const auto res = continue_orbit(fam, ComMap::State(std::acos((1 - rho) * period / g0), period), g0, 0.1, 3.0,
                                  {.direction = -1});
  const auto bc = located(res, EventType::border_collision);
  REQUIRE(bc.size() == 1);
  CHECK_THAT(bc[0], WithinAbs((1 - rho) * period, 1e-8));
  CHECK(located(res, EventType::fold).empty());
}

TEST_CASE("exact bouncing ball: period-1 flip at the closed-form Gamma", "[physics]") {
  // Period-1 bouncing (V = π, flight 2π) flips at Γ² = (π(1−e)/(1+e))² + (2(1+e²)/(1+e)²)²
  // (trace of the exact map's Jacobian = −(1 + det), det = e²; Luck & Mehta, PRE 48, 3988
  // (1993)). Independent of the map's root solve and implicit-differentiation Jacobian.
  for (double e : {0.5, 0.8}) {
    CAPTURE(e);
    const auto fam = [e](double g) { return BouncingBallMap{.big_gamma = g, .e = e}; };
    const double g_sn = pi * (1 - e) / (1 + e);
    const double g_pd = std::sqrt(g_sn * g_sn + std::pow(2 * (1 + e * e) / ((1 + e) * (1 + e)), 2));
    const double g0 = 0.5 * (g_sn + g_pd);
    const BouncingBallMap::State x0(std::acos(g_sn / g0), pi);
    const auto res = continue_orbit(fam, x0, g0, g0, 1.2 * g_pd);
    const auto pd = located(res, EventType::flip);
    REQUIRE(pd.size() == 1);
    CHECK_THAT(pd[0], WithinAbs(g_pd, 1e-8));
  }
}

TEST_CASE("continuation: bad intervals and options are rejected", "[unit]") {
  const auto fam = [](double r) { return LogisticMap{.r = r}; };
  CHECK_THROWS_AS(continue_orbit(fam, LogisticMap::State(0.6), 2.8, 3.0, 2.0), InvalidArgument);
  CHECK_THROWS_AS(continue_orbit(fam, LogisticMap::State(0.6), 4.0, 2.0, 3.0), InvalidArgument);
  CHECK_THROWS_AS(continue_orbit(fam, LogisticMap::State(0.6), 2.8, 2.0, 3.0, {.step = -1}), InvalidArgument);
  // A start where Newton finds a fixed point when period 2 was asked for: a status, not a throw.
  const auto r = continue_orbit(fam, LogisticMap::State(0.6), 2.8, 2.0, 3.0, {.period = 2});
  CHECK(r.status != Status::ok);
  CHECK(r.message.find("minimal period 1") != std::string::npos);
}
