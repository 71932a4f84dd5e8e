// SPDX-License-Identifier: MIT
// Open Toda lattice: both brackets Poisson and compatible, the Lenard–Magri chain, involution
// and conservation (Flaschka 1974; Damianou, J. Math. Phys. 35, 5511, 1994), with negative controls.
#include <cmath>

#include "bihamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"

using namespace tapdyn::bihamiltonian;
using tapdyn::testing::residual;
using tapdyn::testing::worst;

namespace {
// The target for analytic/AD derivatives (residuals measured ≤ 2e-16, 2026-12-17, x86-64 GCC 12).
constexpr double algebraic = 1e-12;
// The conservation target along the Gauss–Legendre trajectory (measured ≤ 8e-16).
constexpr double conserved = 1e-10;
// A negative control must miss its tolerance by this factor (the 10^6).
constexpr double margin = 1e6;
}  // namespace

TEST_CASE("Toda n = 4, 6: Poisson, compatible, Lenard-Magri k = 1..3, involutive, conserved", "[physics]") {
  const int n = GENERATE(4, 6);
  CAPTURE(n);
  const auto sys = toda(n);
  const auto r = run_checks(sys, {.samples = 20});
  INFO(format_report(r));
  REQUIRE(r.status == tapdyn::Status::ok);
  CHECK(r.failures == 0);
  CHECK(worst(r, "skew") <= algebraic);
  CHECK(worst(r, "jacobi") <= algebraic);
  CHECK(worst(r, "compatibility") <= algebraic);
  for (int k = 1; k <= 3; ++k) {
    const double l = residual(r, "lenard", "P1.dH" + std::to_string(k) + "=P0.dH" + std::to_string(k + 1));
    CAPTURE(k);
    REQUIRE(l >= 0.0);
    CHECK(l <= algebraic);
  }
  CHECK(tapdyn::testing::count(r, "involution") == n * (n - 1));  // all pairs, both brackets
  CHECK(worst(r, "involution") <= algebraic);
  CHECK(tapdyn::testing::count(r, "conservation") == n);
  CHECK(worst(r, "conservation") <= conserved);
}

TEST_CASE("Toda: P0 grad H2 is Flaschka's image of the canonical Toda flow", "[physics]") {
  // Independent of the brackets: q̇ = p, ṗ_i = −∂V/∂q_i with V = Σ exp(q_i − q_{i+1}); the map
  // a_i = ½exp((q_i − q_{i+1})/2), b_i = −½p_i gives ȧ_i = ½a_i(q̇_i − q̇_{i+1}), ḃ_i = −½ṗ_i.
  const int n = 5;
  const auto sys = toda(n);
  Eigen::VectorXd q(n), p(n);
  q << 0.3, -0.1, 0.4, 0.0, -0.6;
  p << 0.5, -0.2, 0.1, 0.7, -0.3;
  Eigen::VectorXd x(2 * n - 1), expected(2 * n - 1);
  Eigen::VectorXd pdot = Eigen::VectorXd::Zero(n);
  for (int i = 0; i + 1 < n; ++i) {
    const double e = std::exp(q(i) - q(i + 1));
    pdot(i) -= e;
    pdot(i + 1) += e;
  }
  for (int i = 0; i + 1 < n; ++i) {
    x(i) = 0.5 * std::exp(0.5 * (q(i) - q(i + 1)));
    expected(i) = 0.5 * x(i) * (p(i) - p(i + 1));
  }
  for (int i = 0; i < n; ++i) {
    x(n - 1 + i) = -0.5 * p(i);
    expected(n - 1 + i) = -0.5 * pdot(i);
  }
  const Eigen::VectorXd got = sys.structures[0].matrix(x) * gradient(sys.functions[1], x);
  CHECK((got - expected).cwiseAbs().maxCoeff() <= 1e-15);  // a few products of O(1) numbers: round-off
  // The quadratic bracket gives the same flow from H1 = tr L (the k = 1 link of the chain).
  const Eigen::VectorXd got1 = sys.structures[1].matrix(x) * gradient(sys.functions[0], x);
  CHECK((got1 - expected).cwiseAbs().maxCoeff() <= 1e-15);
}

TEST_CASE("Toda gradients of tr L^k/k agree with central differences", "[unit]") {
  const auto sys = toda(4);
  const Eigen::VectorXd x = sys.sample(3);
  for (const auto& f : sys.functions) {
    Function fd = f;
    fd.gradient = nullptr;
    CAPTURE(f.name);
    // central differences: error ~ε^(2/3) ≈ 4e-11 relative; 1e-6 is the house tolerance.
    CHECK((gradient(f, x) - gradient(fd, x)).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + gradient(f, x).cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Toda negative control: the 1/2 of {a_i, a_(i+1)} changed to 0.6 breaks Jacobi and compatibility", "[physics]") {
  const int n = GENERATE(4, 6);
  CAPTURE(n);
  const auto r = run_checks(toda(n, 0.6), {.samples = 20, .trajectory = false});
  INFO(format_report(r));
  CHECK(residual(r, "jacobi", "P0(automatic)") <= algebraic);  // the linear bracket is untouched
  CHECK(residual(r, "jacobi", "P1(automatic)") >= margin * algebraic);
  CHECK(worst(r, "compatibility") >= margin * algebraic);
  // It also breaks the chain from k = 2 on (the a_i a_{i+1} term meets ∂H_k/∂a only for k ≥ 2).
  CHECK(residual(r, "lenard", "P1.dH2=P0.dH3") >= margin * algebraic);
  CHECK(r.failures > 0);
}

TEST_CASE("Toda negative control: a perturbed Hamiltonian breaks Lenard-Magri, involution and conservation", "[physics]") {
  const int n = 6;
  auto sys = toda(n);
  // H3 → H3 + 0.1 Σ b_i³: not a function of the spectrum of L.
  Function& h3 = sys.functions[2];
  const auto v = h3.value;
  const auto g = h3.gradient;
  h3.value = [v, n](const Eigen::VectorXd& x) { return v(x) + 0.1 * x.tail(n).array().cube().sum(); };
  h3.gradient = [g, n](const Eigen::VectorXd& x) {
    Eigen::VectorXd d = g(x);
    d.tail(n) += 0.3 * x.tail(n).array().square().matrix();
    return d;
  };
  const auto r = run_checks(sys, {.samples = 20});
  INFO(format_report(r));
  CHECK(residual(r, "lenard", "P1.dH2=P0.dH3") >= margin * algebraic);
  CHECK(residual(r, "lenard", "P1.dH3=P0.dH4") >= margin * algebraic);
  CHECK(residual(r, "involution", "{H2,H3}_P0") >= margin * algebraic);
  CHECK(residual(r, "conservation", "H3|x'=P0.dH2") >= margin * conserved);
  // The untouched links still hold.
  CHECK(residual(r, "lenard", "P1.dH1=P0.dH2") <= algebraic);
  CHECK(residual(r, "conservation", "H4|x'=P0.dH2") <= conserved);
}
