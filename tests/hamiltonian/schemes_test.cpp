// SPDX-License-Identifier: MIT
// Conformance of every registered scheme (schemes.hpp), driven by the registry: a scheme added
// with one register line is tested here without editing a list.
//  - order: observed log2(e(h)/e(h/2)) within ±0.2 of order() on problems with exact solutions
//    (also the check that every coefficient set is typed in correctly: a wrong digit breaks an
//    order condition and the observed order drops);
//  - symplectic: ‖MᵀΩM − Ω‖ ≈ 0 for the step map M, and clearly not for the non-symplectic ones;
//  - symmetric: n steps of h then n steps of −h return to the start.
#include <cmath>
#include <map>
#include <string>

#include "hamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/schemes.hpp"

using namespace tapdyn::hamiltonian;
using Catch::Matchers::Contains;

namespace {

// Observed orders within ±0.2 of order() (issue 12).
constexpr double order_tolerance = 0.2;
// Errors of n steps below 100·n·ε are contaminated by accumulated round-off (≈ n·ε·|z|, |z| ≈ 1):
// only step pairs whose finer error exceeds it are used (derived, ×100 margin).
double error_floor(long long n) { return 100.0 * static_cast<double>(n) * 2.2e-16; }

// ‖MᵀΩM − Ω‖ ≤ 1e-9 (issue 6): the finite-difference Jacobian is good to ~1e-10 (support.hpp).
constexpr double symplectic_tolerance = 1e-9;
// A non-symplectic fixed-step scheme must fail clearly: a defect above 10× the tolerance. RK4's
// defect is O(h^5) per step: measured 9.3e-6 (vortices, h = 0.05) and 5.6e-8 (magnets, h = 0.1).
constexpr double non_symplectic_defect_min = 10.0 * symplectic_tolerance;
// n steps there and back: round-off of ~n·1e-14 (house style); issue 6 asks for 1e-12 at n = 100.
constexpr double reversibility_tolerance = 1e-12;

/// A problem with an exact solution at t_end, or a state for the structure checks (t_end: the
/// step). The BEC has no order problem of its own: its schemes are the vortices' (pair flows,
/// general ones), and a lone BEC vortex is integrated exactly by the pair splitting.
struct Problem {
  std::string name;
  System system;
  Eigen::VectorXd z0, exact;
  double t_end = 0.0;
};

std::vector<Problem> order_problems() {
  std::vector<Problem> v;
  {
    // Aref's collapse, up to 0.8τ: the shape shrinks by √5 and the velocities grow fivefold,
    // large enough errors that even the 8th-order schemes reach their asymptotic regime above
    // the round-off floor.
    const tapdyn::testing::CollapseSolution c;
    v.push_back({"vortex collapse", c.sys, c.z0, c.at(0.8 * c.tau), 0.8 * c.tau});
  }
  {
    // Magnets γ = 1 at ±a(cos ωt, sin ωt) and at the origin, trap 1: the outer ones feel
    // 1/(2a) + 1/a outwards and a inwards, so ω² = 1 − 3/(2a²); a = 2 gives ω² = 5/8.
    const double a = 2.0, w = std::sqrt(1.0 - 1.5 / (a * a)), t_end = 3.0;
    auto state = [&](double t) {
      Eigen::VectorXd s(12);
      const double cs = std::cos(w * t), sn = std::sin(w * t);
      s << a * cs, a * sn, -a * cs, -a * sn, 0.0, 0.0,  // positions
          -a * w * sn, a * w * cs, a * w * sn, -a * w * cs, 0.0, 0.0;  // velocities
      return s;
    };
    v.push_back({"rotating magnet triple", PointMagnets{{1.0, 1.0, 1.0}, 2, 1.0}, state(0.0), state(t_end), t_end});
  }
  return v;
}

/// States for the structure checks: one per system, without symmetries.
std::vector<Problem> structure_problems() {
  std::vector<Problem> v;
  const auto c = tapdyn::testing::four_vortices();
  v.push_back({"four vortices", PointVortices{c.gamma, false}, c.z, {}, 0.05});
  Eigen::VectorXd zm(12);
  zm << 1.0, 0.2, -0.7, 0.5, 0.1, -1.1, 0.3, -0.2, 0.1, 0.4, -0.5, 0.05;
  v.push_back({"three magnets", PointMagnets{{1.0, 0.6, 1.4}, 2, 1.0}, zm, {}, 0.1});
  Eigen::VectorXd zb(6);
  zb << 0.5, 0.1, -0.3, 0.6, 0.2, -0.7;
  v.push_back({"three BEC vortices", BecVortices{{{1.0, -1.0, 0.5}, false}, 0.7, 2.0}, zb, {}, 0.05});
  return v;
}

Eigen::VectorXd run_steps(const Scheme& s, const System& sys, Eigen::VectorXd z, double dt, long long n) {
  AnyStepper st = s.make();
  std::visit([&](const auto& y) { z = tapdyn::testing::run_steps(y, st, z, dt, n); }, sys);
  return z;
}

// Errors at n = 2, 4, 8, … steps until the error falls below the floor; the observed order is
// log2 of the ratio of the finest pair still above the floor (the most asymptotic one).
double observed_order(const Scheme& s, const Problem& p) {
  double prev = -1.0, order = 0.0;
  for (long long n = 2; n <= (1LL << 15); n *= 2) {
    const double e = (run_steps(s, p.system, p.z0, p.t_end / static_cast<double>(n), n) - p.exact)
                         .lpNorm<Eigen::Infinity>();
    if (e < error_floor(n)) break;
    if (prev > 0.0) order = std::log2(prev / e);
    prev = e;
  }
  return order;
}

// Documented exceptions to ±0.2, by scheme and problem (measured, GCC 12 x86-64):
// Kahan–Li 8 is so accurate on the collapse (3e-11 after 32 steps) that round-off is reached
// while the h^10 term still matters: observed 7.11, 7.28, 7.75 for n = 8…32, rising towards 8
// (a wrong weight would make it fall towards 6 or 4 instead). It meets ±0.2 on the magnets.
double tolerance_for(const std::string& scheme, const std::string& problem) {
  if (scheme == "pair-kahan-li8" && problem == "vortex collapse") return 0.3;
  return order_tolerance;
}

template <class Sys>
Eigen::MatrixXd step_map(const Scheme& s, const Sys& sys, const Eigen::VectorXd& z, double dt) {
  return tapdyn::testing::step_jacobian(sys, [&s] { return s.make(); }, z, dt);
}

double symplectic_defect(const Scheme& s, const Problem& p) {
  return std::visit(
      [&](const auto& y) {
        const Eigen::MatrixXd m = step_map(s, y, p.z0, p.t_end);
        const Eigen::MatrixXd w = symplectic_form(y);
        return (m.transpose() * w * m - w).cwiseAbs().maxCoeff();
      },
      p.system);
}

}  // namespace

TEST_CASE("every registered scheme has its order on every problem it applies to", "[physics]") {
  int checked = 0;
  for (const auto& s : schemes()) {
    for (const auto& p : order_problems()) {
      if (!s.applies_to(p.system.index())) continue;
      CAPTURE(s.name, p.name, s.order);
      if (s.adaptive) {
        // Error-controlled inside each step (local tolerances 1e-10): the error does not scale
        // with h. Its global error stays below 1e-8 at every n (empirical: largest measured
        // 2e-10, on the collapse at n = 2), where a fixed-step scheme at n = 2 is off by ~0.1.
        for (long long n : {2LL, 16LL, 128LL}) {
          const double e = (run_steps(s, p.system, p.z0, p.t_end / static_cast<double>(n), n) - p.exact)
                               .lpNorm<Eigen::Infinity>();
          CAPTURE(n, e);
          CHECK(e < 1e-8);
        }
        continue;
      }
      const double order = observed_order(s, p);
      CAPTURE(order);
      CHECK(std::abs(order - s.order) <= tolerance_for(s.name, p.name));
      ++checked;
    }
  }
  // Every fixed-step scheme meets at least one problem (the registry has 25 schemes today).
  CHECK(checked >= static_cast<int>(schemes().size()) - 1);
}

TEST_CASE("every symplectic scheme satisfies MᵀΩM = Ω, and the others do not", "[conformance]") {
  for (const auto& s : schemes()) {
    for (const auto& p : structure_problems()) {
      if (!s.applies_to(p.system.index())) continue;
      const double defect = symplectic_defect(s, p);
      CAPTURE(s.name, p.name, defect);
      if (s.symplectic) CHECK(defect <= symplectic_tolerance);
      else if (!s.adaptive) CHECK(defect > non_symplectic_defect_min);
      // An adaptive scheme's defect is bounded by its error control, not zero; it claims nothing.
    }
  }
}

TEST_CASE("symmetric schemes return to the start when h -> -h", "[conformance]") {
  const int n = 100;
  for (const auto& s : schemes()) {
    if (!s.symmetric) continue;
    for (const auto& p : structure_problems()) {
      if (!s.applies_to(p.system.index())) continue;
      const double dt = 0.4 * p.t_end;  // 0.02 (vortices), 0.04 (magnets)
      const Eigen::VectorXd there = run_steps(s, p.system, p.z0, dt, n);
      const Eigen::VectorXd back = run_steps(s, p.system, there, -dt, n);
      const double e = (back - p.z0).lpNorm<Eigen::Infinity>();
      CAPTURE(s.name, p.name, e);
      CHECK(e <= reversibility_tolerance);
    }
  }
}

TEST_CASE("the registry: names, structure flags, lookups, run-time registration", "[unit]") {
  const auto& all = schemes();
  std::map<std::string, int> seen;
  for (const auto& s : all) {
    CAPTURE(s.name);
    CHECK(++seen[s.name] == 1);
    CHECK_FALSE(s.reference.empty());
    CHECK_FALSE(s.summary.empty());
    CHECK(s.accepts.size() == std::variant_size_v<System>);
    REQUIRE(s.make);
    CHECK(static_cast<int>(s.make().order()) == s.order);  // the stepper agrees with its entry
  }
  // Defaults: the first name a system accepts.
  CHECK(scheme_names("vortices").front() == "gauss4");
  CHECK(scheme_names("magnets").front() == "gauss4");
  CHECK(find_scheme("pair-yoshida4", "bec").order == 4);
  CHECK_THROWS_WITH(find_scheme("pair", "magnets"), Contains("unknown scheme 'pair' for system magnets") &&
                                                         Contains("verlet-kahan-li8"));
  CHECK_THROWS_WITH(find_scheme("gauss4", "fluid"), Contains("unknown system 'fluid'"));
  CHECK_THROWS_WITH(register_scheme(make_scheme("gauss4", 4, true, true, "r", "s", RungeKutta4{})),
                    Contains("already registered"));
  // A scheme registered at run time is found, listed and runs like a built-in one.
  register_scheme(make_scheme("test-rk4", 4, false, false, "test", "RK4 registered by a test", RungeKutta4{}));
  const auto names = scheme_names("magnets");
  CHECK(names.back() == "test-rk4");
  const Scheme& t = find_scheme("test-rk4", "vortices");
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  RungeKutta4 direct;
  const Eigen::VectorXd a = tapdyn::testing::run_steps(v, direct, c.z, 0.01, 10);
  const Eigen::VectorXd b = run_steps(t, System{v}, c.z, 0.01, 10);
  CHECK((a - b).lpNorm<Eigen::Infinity>() == 0.0);  // the same arithmetic through AnyStepper
}
