// SPDX-License-Identifier: MIT
// User systems against the built-ins beyond orbits (issue 17): Lyapunov spectra, periodic
// orbits and continuation events of the equation files in data/systems/ agree with the
// built-in systems' to the precision each analysis reports. The files are written in the
// built-ins' operation order, so f is the same bit for bit; the Jacobians come from GiNaC
// and may differ from the hand-written ones in rounding order (a few ulp).
// First run (ci build, 2026-12-17): 99 assertions pass in 0.43 s; in the default [physics] tier.
#include <Eigen/Dense>
#include <complex>
#include <filesystem>

#include "support/catch.hpp"
#include "tapdyn/analysis/continuation.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/periodic.hpp"
#include "tapdyn/flows/lyapunov.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/usersys/user_system.hpp"

using namespace tapdyn;
using namespace tapdyn::usersys;
using Catch::Matchers::WithinAbs;

namespace {

std::shared_ptr<const Model> load(const std::string& file) {
  BuildOptions o;
  o.backend = Backend::compiled;
  o.cache_dir = std::filesystem::path(TAPDYN_BINARY_DIR) / "usersys-cache";
  return load_model(std::filesystem::path(TAPDYN_SOURCE_DIR) / "data" / "systems" / file, o);
}

/// Two Lyapunov results agree within their reported precision: every exponent within
/// 3 combined standard errors (a 3-sigma bound on two estimates of one value).
template <class R>
void check_within_errors(const R& a, const R& b) {
  REQUIRE(a.exponents.size() == b.exponents.size());
  for (int i = 0; i < a.exponents.size(); ++i) {
    const double se = std::hypot(a.standard_errors(i), b.standard_errors(i));
    CAPTURE(i, a.exponents(i), b.exponents(i), se);
    CHECK(std::abs(a.exponents(i) - b.exponents(i)) <= 3.0 * se);
  }
}

/// Same periodic orbit: points to Newton's tolerance, multipliers to the same relative size.
/// PeriodicOptions::tolerance (1e-13 of 1 + |x|) bounds each residual, so two converged orbits
/// differ by at most ~ 2e-13 (1 + |x|)/|1 − μ| per coordinate; 1e-10 leaves room for |1 − μ|
/// down to ~ 1e-2 (the orbits below have |1 − μ| > 0.1).
template <class S>
void check_same_orbit(const analysis::PeriodicOrbit<S>& a, const analysis::PeriodicOrbit<S>& b) {
  REQUIRE(a.status == Status::ok);
  REQUIRE(b.status == Status::ok);
  REQUIRE(a.period == b.period);
  REQUIRE(a.stability == b.stability);
  for (std::size_t k = 0; k < a.points.size(); ++k)
    for (int i = 0; i < a.points[k].size(); ++i) CHECK_THAT(b.points[k](i), WithinAbs(a.points[k](i), 1e-10));
  for (int i = 0; i < a.multipliers.size(); ++i)
    CHECK(std::abs(a.multipliers(i) - b.multipliers(i)) <= 1e-9 * std::max(1.0, std::abs(a.multipliers(i))));
}

/// Every event of `a` (type, period, branch) is in `b` at the same parameter to within twice
/// the location tolerance (each location is within locate_tolerance of the event in arclength,
/// which bounds the parameter error).
void check_same_events(const analysis::ContinuationResult& a, const analysis::ContinuationResult& b, double tol) {
  REQUIRE(a.status == b.status);
  REQUIRE(a.events.size() == b.events.size());
  REQUIRE(!a.events.empty());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    CAPTURE(k, analysis::to_string(a.events[k].type), a.events[k].parameter, b.events[k].parameter);
    CHECK(a.events[k].type == b.events[k].type);
    CHECK(a.events[k].period == b.events[k].period);
    CHECK_THAT(b.events[k].parameter, WithinAbs(a.events[k].parameter, 2.0 * tol));
  }
  REQUIRE(a.cascade.size() == b.cascade.size());
}

}  // namespace

TEST_CASE("user files give the built-ins' Lyapunov spectra (standard map, Lorenz) to their standard errors",
          "[physics]") {
  SECTION("standard map, K = 2 (chaotic sea)") {
    UserMap<2> u(load("standard.toml"));
    u.set("k", 2.0);
    const analysis::LyapunovOptions o{.iterations = 200000};
    const Eigen::Vector2d x0(0.5, 0.3);
    const auto rb = analysis::lyapunov_spectrum(maps::StandardMap{.k = 2.0}, x0, o);
    const auto ru = analysis::lyapunov_spectrum(u, x0, o);
    REQUIRE(rb.status == Status::ok);
    REQUIRE(ru.status == Status::ok);
    check_within_errors(rb, ru);
    // Area-preserving: λ1 + λ2 = 0 (exact identity; 1e-10 for the QR's rounding over 2e5 steps).
    CHECK_THAT(ru.exponents.sum(), WithinAbs(0.0, 1e-10));
  }
  SECTION("Lorenz (10, 28, 8/3)") {
    const UserFlow<3> u(load("lorenz.toml"));
    const flows::FlowLyapunovOptions o{.time = 300, .transient = 20};
    const Eigen::Vector3d x0(1, 1, 20);
    const auto rb = flows::flow_lyapunov_spectrum(flows::Lorenz{}, x0, o);
    const auto ru = flows::flow_lyapunov_spectrum(u, x0, o);
    REQUIRE(rb.status == Status::ok);
    REQUIRE(ru.status == Status::ok);
    CHECK(ru.analytic_jacobian);
    check_within_errors(rb, ru);
    // Σλ = div f = −(σ + 1 + β) = −41/3 (exact; the integrator's tolerance gives ~1e-6 here).
    CHECK_THAT(ru.exponents.sum(), WithinAbs(-(10.0 + 1.0 + 8.0 / 3.0), 1e-4));
  }
}

TEST_CASE("user files give the built-ins' periodic orbits and multipliers (Henon, standard map, Duffing)", "[physics]") {
  using analysis::periodic_orbit;
  SECTION("Henon a = 1.4, b = 0.3: the saddle fixed point and the period-2 orbit") {
    const UserMap<2> u(load("henon.toml"));
    const maps::HenonMap b{};
    for (const auto& [p, guess] : {std::pair{1, Eigen::Vector2d(0.6, 0.2)}, std::pair{2, Eigen::Vector2d(-0.5, 0.3)}}) {
      CAPTURE(p);
      const auto ob = periodic_orbit(b, guess, {.period = p});
      const auto ou = periodic_orbit(u, guess, {.period = p});
      check_same_orbit(ob, ou);
    }
  }
  SECTION("standard map K = 0.5: the elliptic fixed point (0, 0) and the hyperbolic one (pi, 0)") {
    UserMap<2> u(load("standard.toml"));
    u.set("k", 0.5);
    const maps::StandardMap b{.k = 0.5};
    for (const Eigen::Vector2d& guess : {Eigen::Vector2d(0.1, 0.05), Eigen::Vector2d(3.0, 0.1)}) {
      const auto ob = periodic_orbit(b, guess, {.period = 1});
      const auto ou = periodic_orbit(u, guess, {.period = 1});
      check_same_orbit(ob, ou);
    }
  }
  SECTION("Duffing: the period-1 orbit of the stroboscopic map (gamma = 0.2)") {
    UserFlow<2> u(load("duffing.toml"));
    u.set("gamma", 0.2);
    const flows::StroboscopicMap sb(flows::Duffing{.gamma = 0.2});
    const flows::StroboscopicMap su(u);
    const Eigen::Vector2d guess(1.0, 0.0);
    const auto ob = periodic_orbit(sb, guess, {.period = 1, .tolerance = 1e-11});
    const auto ou = periodic_orbit(su, guess, {.period = 1, .tolerance = 1e-11});
    // The same right-hand side and forcing period bit for bit: the same integration, and the
    // same orbit to Newton's (finite-difference Jacobian) tolerance.
    check_same_orbit(ob, ou);
  }
}

TEST_CASE("user files give the built-ins' continuation events (logistic cascade, Henon fold and flips)", "[physics]") {
  SECTION("logistic r in [2.8, 3.5699]: flips of periods 1..16") {
    const UserMap<1> u(load("logistic.toml"));
    const auto fb = [](double r) { return maps::LogisticMap{.r = r}; };
    const auto fu = [&u](double r) {
      UserMap<1> m = u;
      m.set("r", r);
      return m;
    };
    const analysis::ContinuationOptions o{.max_period = 16};
    const auto rb = analysis::continue_orbit(fb, maps::LogisticMap::State(0.6), 2.8, 2.8, 3.5699, o);
    const auto ru = analysis::continue_orbit(fu, UserMap<1>::State(0.6), 2.8, 2.8, 3.5699, o);
    check_same_events(rb, ru, o.locate_tolerance);
    CHECK(ru.cascade.size() >= 5);  // periods 1, 2, 4, 8, 16
  }
  SECTION("Henon b = 0.3: fold of the fixed points and the flips up to period 8") {
    const UserMap<2> u(load("henon.toml"));
    const double b = 0.3, a0 = 0.2;
    const auto fb = [b](double a) { return maps::HenonMap{.a = a, .b = b}; };
    const auto fu = [&u](double a) {
      UserMap<2> m = u;
      m.set("a", a);
      return m;
    };
    const double x0 = (-(1 - b) + std::sqrt((1 - b) * (1 - b) + 4 * a0)) / (2 * a0);
    for (const int dir : {-1, 1}) {
      CAPTURE(dir);
      const analysis::ContinuationOptions o{.direction = dir, .max_period = 8};
      const auto rb = analysis::continue_orbit(fb, Eigen::Vector2d(x0, b * x0), a0, -0.5, 1.06, o);
      const auto ru = analysis::continue_orbit(fu, Eigen::Vector2d(x0, b * x0), a0, -0.5, 1.06, o);
      check_same_events(rb, ru, o.locate_tolerance);
    }
  }
}
