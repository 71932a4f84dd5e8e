// SPDX-License-Identifier: MIT
// KdV on a periodic grid with spectral derivatives: Magri's operators B0 = ∂x, B1 = ∂x³ + 4u∂x + 2u_x.
#include <cmath>
#include <numbers>

#include "bihamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"

using namespace tapdyn::bihamiltonian;
using tapdyn::testing::residual;
using tapdyn::testing::worst;

namespace {
// Issue target for the Lenard relation and for conservation on smooth data (measured ≤ 4e-15).
constexpr double target = 1e-10;
constexpr double margin = 1e6;
}  // namespace

TEST_CASE("KdV: spectral D differentiates trigonometric polynomials exactly and is skew", "[unit]") {
  const int n = 32;
  const double l = 10.0;
  const auto sys = kdv(n, l);
  const Eigen::MatrixXd d = sys.structures[0].matrix(Eigen::VectorXd::Zero(n)) * (l / n);
  CHECK((d + d.transpose()).cwiseAbs().maxCoeff() == 0.0);
  Eigen::VectorXd u(n), du(n);
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * std::numbers::pi * 3.0 * (l * i / n) / l;
    u(i) = std::sin(th);
    du(i) = 2.0 * std::numbers::pi * 3.0 / l * std::cos(th);
  }
  CHECK((d * u - du).cwiseAbs().maxCoeff() < 1e-13);  // exact up to FFT round-off (~n ε |κ|)
}

TEST_CASE("KdV: Lenard relation B0 dH_(k+1) = B1 dH_k, k = 0, 1, 2, and both-bracket involution on band-limited data",
          "[physics]") {
  const auto r = run_checks(kdv(64), {.samples = 10, .trajectory = false});
  INFO(format_report(r));
  CHECK(tapdyn::testing::count(r, "lenard") == 3);
  CHECK(worst(r, "lenard") <= target);
  CHECK(worst(r, "involution") <= target);
  CHECK(worst(r, "skew") <= 1e-12);
  CHECK(r.failures == 0);
}

TEST_CASE("KdV: Lenard relation holds pointwise on smooth non-band-limited data (u = 0.2 exp(sin x))", "[physics]") {
  // n = 64: the coefficients of exp(4 sin x) (the highest power met) fall below 1e-25 by mode 32.
  const int n = 64;
  const double l = 2.0 * std::numbers::pi;
  auto sys = kdv(n, l);
  sys.sample = [n, l](std::uint64_t seed) {
    Eigen::VectorXd u(n);
    for (int i = 0; i < n; ++i) u(i) = 0.2 * std::exp(std::sin(l * i / n + 0.1 * static_cast<double>(seed)));
    return u;
  };
  const auto r = run_checks(sys, {.samples = 3, .trajectory = false});
  INFO(format_report(r));
  CHECK(worst(r, "lenard") <= target);
}

TEST_CASE("KdV: the soliton conserves H0..H3 along the spectral Gauss-Legendre trajectory", "[physics]") {
  const auto sys = kdv(128, 40.0, 1.0);
  // The trajectory alone (the algebraic checks at n = 128 cost O(n⁴) a point; they run at n = 64 above).
  const auto c = conservation(sys.structures[0], sys.functions[2], sys.functions, sys.initial, sys.dt, sys.duration);
  REQUIRE(c.status == tapdyn::Status::ok);
  REQUIRE(c.drift.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CAPTURE(k, c.drift[k]);
    CHECK(c.drift[k] <= target);
  }
}

TEST_CASE("KdV: B1 truncated to the grid is not a Poisson tensor (reported as INFO)", "[physics]") {
  const auto r = run_checks(kdv(32), {.samples = 2, .trajectory = false});
  INFO(format_report(r));
  CHECK(residual(r, "jacobi", "P0(analytic)") == 0.0);
  CHECK(residual(r, "jacobi", "P1(analytic)") > 1e-4);  // measured 2e-2 at n = 128
  CHECK(r.failures == 0);  // INFO rows are not failures
}

TEST_CASE("KdV negative control: the 5 of 5u^4 in H3 changed to 4.9 breaks the chain's last link", "[physics]") {
  const int n = 64;
  auto sys = kdv(n);
  Function& h3 = sys.functions[3];
  const auto v = h3.value;
  const auto g = h3.gradient;
  const double dx = 40.0 / n;
  h3.value = [v, dx](const Eigen::VectorXd& u) { return v(u) - 0.1 * dx * u.array().pow(4).sum(); };
  h3.gradient = [g, dx](const Eigen::VectorXd& u) -> Eigen::VectorXd { return g(u) - 0.4 * dx * u.array().cube().matrix(); };
  const auto r = run_checks(sys, {.samples = 10, .trajectory = false});
  INFO(format_report(r));
  CHECK(residual(r, "lenard", "P1.dH2=P0.dH3") >= margin * target);
  CHECK(residual(r, "lenard", "P1.dH1=P0.dH2") <= target);
}
