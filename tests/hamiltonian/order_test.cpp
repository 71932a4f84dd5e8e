// SPDX-License-Identifier: MIT
// Observed orders: global error ∝ h^p on problems with exact solutions, for every scheme.
// This is also the check that every coefficient set is typed in correctly: a wrong digit in
// a composition weight breaks an order condition and the observed order drops.
#include <functional>
#include <string>

#include "hamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

using namespace tapdyn::hamiltonian;

namespace {

// Observed orders must be within ±0.15 of order() (issue 6).
constexpr double order_tolerance = 0.15;
// Errors of n steps below 100·n·ε are contaminated by accumulated round-off (≈ n·ε·|z|, |z| ≈ 1):
// only step pairs whose finer error exceeds it are used (derived, ×100 margin).
double error_floor(long long n) { return 100.0 * static_cast<double>(n) * 2.2e-16; }

using Run = std::function<Eigen::VectorXd(long long n)>;

// Errors at n = 2, 4, 8, … steps until the error falls below the floor; the observed order
// is log2 of the ratio of the finest pair still above the floor (the most asymptotic one).
double observed_order(const Run& run, const Eigen::VectorXd& exact) {
  double prev = -1.0, p = 0.0;
  for (long long n = 2; n <= (1LL << 15); n *= 2) {
    const double e = (run(n) - exact).lpNorm<Eigen::Infinity>();
    if (e < error_floor(n)) break;
    if (prev > 0.0) p = std::log2(prev / e);
    prev = e;
  }
  return p;
}

template <class Sys, class Stepper>
Run runner(const Sys& s, Stepper proto, Eigen::VectorXd z0, double t_end) {
  return [=](long long n) mutable {
    Stepper st = proto;
    return tapdyn::testing::run_steps(s, st, z0, t_end / static_cast<double>(n), n);
  };
}

struct Case {
  std::string name;
  int order;
  Run run;
  double tolerance = order_tolerance;
};

}  // namespace

TEST_CASE("every vortex scheme has its order on the closed-form collapse", "[physics]") {
  const tapdyn::testing::CollapseSolution c;
  // Up to 0.8τ the shape shrinks by √5 and the velocities grow fivefold: large enough errors that
  // even the 8th-order compositions reach their asymptotic regime above the round-off floor.
  const double t_end = 0.8 * c.tau;
  const Eigen::VectorXd exact = c.at(t_end);
  using CM = CompositionMethod;
  const std::vector<Case> cases{
      {"gauss1 (implicit midpoint)", 2, runner(c.sys, GaussLegendre<1>{}, c.z0, t_end)},
      {"gauss2", 4, runner(c.sys, GaussLegendre<2>{}, c.z0, t_end)},
      {"gauss3", 6, runner(c.sys, GaussLegendre<3>{}, c.z0, t_end)},
      {"midpoint yoshida4", 4, runner(c.sys, Composition<ImplicitMidpoint>{CM::yoshida4}, c.z0, t_end)},
      {"midpoint suzuki4", 4, runner(c.sys, Composition<ImplicitMidpoint>{CM::suzuki4}, c.z0, t_end)},
      {"midpoint yoshida6", 6, runner(c.sys, Composition<ImplicitMidpoint>{CM::yoshida6}, c.z0, t_end)},
      {"pair splitting", 2, runner(c.sys, PairSplitting{}, c.z0, t_end)},
      {"pair yoshida4", 4, runner(c.sys, Composition<PairSplitting>{CM::yoshida4}, c.z0, t_end)},
      {"pair suzuki4", 4, runner(c.sys, Composition<PairSplitting>{CM::suzuki4}, c.z0, t_end)},
      {"pair yoshida6", 6, runner(c.sys, Composition<PairSplitting>{CM::yoshida6}, c.z0, t_end)},
      {"pair kahan-li6", 6, runner(c.sys, Composition<PairSplitting>{CM::kahan_li6}, c.z0, t_end)},
      {"pair yoshida8", 8, runner(c.sys, Composition<PairSplitting>{CM::yoshida8}, c.z0, t_end)},
      // Kahan–Li 8 is so accurate here (3e-11 after 32 steps) that round-off is reached while
      // the h^10 term still matters: observed 7.11, 7.28, 7.75 for n = 8…32, rising towards 8
      // (a wrong weight would make it fall towards 6 or 4 instead). It meets ±0.15 on the
      // magnets below; here ±0.3 (empirical, 2026-12-13, GCC 12 x86-64).
      {"pair kahan-li8", 8, runner(c.sys, Composition<PairSplitting>{CM::kahan_li8}, c.z0, t_end), 0.3},
      {"rk4", 4, runner(c.sys, RungeKutta4{}, c.z0, t_end)},
  };
  for (const auto& k : cases) {
    const double p = observed_order(k.run, exact);
    CAPTURE(k.name, k.order, p);
    CHECK(std::abs(p - k.order) <= k.tolerance);
  }
}

TEST_CASE("every separable scheme has its order on a rotating magnet triple in the trap", "[physics]") {
  // Magnets γ = 1 at ±a(cos ωt, sin ωt) and at the origin, trap 1: the outer ones feel
  // 1/(2a) + 1/a outwards and a inwards, so ω² = 1 − 3/(2a²); a = 2 gives ω² = 5/8.
  PointMagnets m{{1.0, 1.0, 1.0}, 2, 1.0};
  const double a = 2.0, w = std::sqrt(1.0 - 1.5 / (a * a)), t_end = 3.0;
  auto state = [&](double t) {
    Eigen::VectorXd s(12);
    const double cs = std::cos(w * t), sn = std::sin(w * t);
    s << a * cs, a * sn, -a * cs, -a * sn, 0.0, 0.0,  // positions
        -a * w * sn, a * w * cs, a * w * sn, -a * w * cs, 0.0, 0.0;  // velocities
    return s;
  };
  const Eigen::VectorXd z0 = state(0.0), exact = state(t_end);
  using CM = CompositionMethod;
  const std::vector<Case> cases{
      {"stormer-verlet", 2, runner(m, DriftKick{}, z0, t_end)},
      {"yoshida4", 4, runner(m, Composition<DriftKick>{CM::yoshida4}, z0, t_end)},
      {"suzuki4", 4, runner(m, Composition<DriftKick>{CM::suzuki4}, z0, t_end)},
      {"yoshida6", 6, runner(m, Composition<DriftKick>{CM::yoshida6}, z0, t_end)},
      {"kahan-li6", 6, runner(m, Composition<DriftKick>{CM::kahan_li6}, z0, t_end)},
      {"yoshida8", 8, runner(m, Composition<DriftKick>{CM::yoshida8}, z0, t_end)},
      {"kahan-li8", 8, runner(m, Composition<DriftKick>{CM::kahan_li8}, z0, t_end)},
      {"pefrl", 4, runner(m, DriftKick{pefrl_coefficients()}, z0, t_end)},
      // Blanes–Moan S6: six stages, order 4 (the reference table's "S6" counts stages).
      {"blanes-moan-s6", 4, runner(m, DriftKick{blanes_moan_s6_coefficients()}, z0, t_end)},
      {"odeint mclachlan", 4, runner(m, McLachlanRkn{}, z0, t_end)},
      {"gauss2", 4, runner(m, GaussLegendre<2>{}, z0, t_end)},
      {"rk4", 4, runner(m, RungeKutta4{}, z0, t_end)},
  };
  for (const auto& k : cases) {
    const double p = observed_order(k.run, exact);
    CAPTURE(k.name, k.order, p);
    CHECK(std::abs(p - k.order) <= k.tolerance);
  }
}
