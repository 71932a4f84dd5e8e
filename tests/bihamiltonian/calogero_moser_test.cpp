// SPDX-License-Identifier: MIT
// Rational Calogero–Moser: tr L^k (k = 1..N) in involution and conserved (Moser, Adv. Math. 16, 197, 1975).
#include <cmath>

#include "bihamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"

using namespace tapdyn::bihamiltonian;
using tapdyn::testing::residual;
using tapdyn::testing::worst;

namespace {
constexpr double algebraic = 1e-12;  // issue target with analytic gradients (measured ≤ 2e-16)
constexpr double conserved = 1e-10;  // issue target: tr L^k conserved to 1e-10 (measured ≤ 1e-14)
constexpr double margin = 1e6;
}  // namespace

TEST_CASE("Calogero-Moser N = 3, 5: tr L^k/k, k = 1..N, in involution and conserved to 1e-10", "[physics]") {
  const int n = GENERATE(3, 5);
  const double g = GENERATE(0.5, 1.5);
  CAPTURE(n, g);
  const auto r = run_checks(calogero_moser(n, g), {.samples = 20});
  INFO(format_report(r));
  REQUIRE(r.status == tapdyn::Status::ok);
  CHECK(r.failures == 0);
  CHECK(worst(r, "involution") <= algebraic);
  CHECK(tapdyn::testing::count(r, "conservation") == n);
  CHECK(worst(r, "conservation") <= conserved);
}

TEST_CASE("Calogero-Moser: canonical flow of I2 is Newton's law with the 1/r^2 repulsion", "[physics]") {
  // q̈_j = 2g² Σ_{k≠j} (q_j − q_k)^−3; first order: q̇ = p, ṗ_j = 2g² Σ (q_j − q_k)^−3.
  const int n = 4;
  const double g = 0.7;
  const auto sys = calogero_moser(n, g);
  const Eigen::VectorXd x = sys.sample(9);
  const Eigen::VectorXd f = sys.structures[0].matrix(x) * gradient(sys.functions[1], x);
  for (int j = 0; j < n; ++j) {
    double a = 0.0;
    for (int k = 0; k < n; ++k)
      if (k != j) a += 2.0 * g * g / std::pow(x(j) - x(k), 3);
    CHECK_THAT(f(j), Catch::Matchers::WithinAbs(x(n + j), 1e-14));
    CHECK_THAT(f(n + j), Catch::Matchers::WithinRel(a, 1e-13));  // round-off of an n-term sum
  }
  // The gradients of I_k agree with central differences (house tolerance 1e-6).
  for (const auto& h : sys.functions) {
    Function fd = h;
    fd.gradient = nullptr;
    CAPTURE(h.name);
    CHECK((gradient(h, x) - gradient(fd, x)).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + gradient(h, x).cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Calogero-Moser negative control: the 1/r^2 potential changed to 1/r^2.1 is not integrable by this Lax matrix",
          "[physics]") {
  // Replace I2 (the flow) by ½Σp² + g²Σ|q_j − q_k|^−2.1: the Lax invariants I3, I4 are then not conserved.
  const int n = 4;
  auto sys = calogero_moser(n, 1.0);
  Function h;
  h.name = "H'";
  h.source = DerivativeSource::finite_difference;
  h.value = [n](const Eigen::VectorXd& x) {
    double v = 0.5 * x.tail(n).squaredNorm();
    for (int j = 0; j < n; ++j)
      for (int k = j + 1; k < n; ++k) v += std::pow(std::abs(x(j) - x(k)), -2.1);
    return v;
  };
  sys.functions[1] = h;
  const auto r = run_checks(sys, {.samples = 5});
  INFO(format_report(r));
  CHECK(residual(r, "conservation", "I3|x'=P0.dH'") >= margin * conserved);
  CHECK(residual(r, "conservation", "I4|x'=P0.dH'") >= margin * conserved);
  CHECK(r.failures > 0);
}
