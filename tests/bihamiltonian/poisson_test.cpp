// SPDX-License-Identifier: MIT
// The checkers themselves on structures whose answers are known in closed form.
#include <cmath>

#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/checks.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"

using namespace tapdyn::bihamiltonian;

namespace {
// so(3)* Lie–Poisson structure (rigid body): P_ij = ε_ijk v_k with v = x; in R³ the Jacobi
// identity is v·curl v = 0, true for v = x. `c` ≠ 0 adds a rotation, v = (x1 − c x2, x2 + c x1, x3),
// with v·curl v = 2c x3 ≠ 0: a skew field that is not Poisson.
struct Rigid {
  double c = 0.0;
  template <class V>
  auto operator()(const V& x) const {
    using T = typename V::Scalar;
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(3, 3);
    m(1, 2) = T(x(0) - c * x(1));
    m(2, 0) = T(x(1) + c * x(0));
    m(0, 1) = x(2);
    m(2, 1) = -m(1, 2);
    m(0, 2) = -m(2, 0);
    m(1, 0) = -m(0, 1);
    return m;
  }
};
const std::vector<Eigen::VectorXd> points() {
  return {Eigen::Vector3d(0.3, -1.2, 0.7), Eigen::Vector3d(1.1, 0.4, -0.5), Eigen::Vector3d(-0.8, 0.9, 1.3)};
}
// Round-off level of the scaled residuals with exact derivatives (derived: 3-term sums of
// products of exact inputs; a few ulps).
constexpr double exact = 1e-15;
}  // namespace

TEST_CASE("Jacobi checker: so(3) passes, a broken coefficient fails", "[unit]") {
  const auto good = automatic_structure("so3", 3, Rigid{});
  CHECK(skew_residual(good, points()) == 0.0);
  CHECK(jacobi_residual(good, points()) <= exact);
  // c = 0.1: J^{012} ∝ 2c x3, about 0.1 of its terms, ≥ 1e10 over round-off.
  const auto bad = automatic_structure("so3 broken", 3, Rigid{0.1});
  CHECK(jacobi_residual(bad, points()) > 1e-2);
}

TEST_CASE("AD derivatives agree with finite differences; the FD fallback is used when none are given", "[unit]") {
  const auto ad = automatic_structure("so3 broken", 3, Rigid{0.3});
  PoissonStructure fd = ad;
  fd.derivatives = nullptr;
  fd.source = DerivativeSource::finite_difference;
  for (const auto& x : points()) {
    const auto a = derivatives(ad, x), f = derivatives(fd, x);
    for (std::size_t l = 0; l < 3; ++l) CHECK((a[l] - f[l]).cwiseAbs().maxCoeff() < 1e-9);  // linear P: FD exact to ~ε/h ≈ 3e-11
  }
  // Same verdict on the broken structure through either path.
  CHECK(jacobi_residual(fd, points()) > 1e-2);
}

TEST_CASE("Casimir of so(3): |x|² is in involution with everything and conserved", "[unit]") {
  const auto p = automatic_structure("so3", 3, Rigid{});
  const auto casimir = automatic_function("C", [](const auto& x) { return (x(0) * x(0) + x(1) * x(1) + x(2) * x(2)); });
  // Euler's rigid body H = ½Σx_i²/I_i with I = (1, 2, 3).
  const auto h = automatic_function("H", [](const auto& x) { return 0.5 * x(0) * x(0) + 0.25 * x(1) * x(1) + x(2) * x(2) / 6.0; });
  CHECK(involution_residual(p, casimir, h, points()) <= exact);
  const auto c = conservation(p, h, {h, casimir}, Eigen::Vector3d(0.3, -1.2, 0.7), 0.01, 10.0);
  REQUIRE(c.status == tapdyn::Status::ok);
  CHECK(c.drift[0] < 1e-13);  // both quadratic: Gauss–Legendre conserves them to round-off
  CHECK(c.drift[1] < 1e-13);
}

TEST_CASE("validation names the field and the value", "[unit]") {
  CheckOptions o;
  o.samples = 0;
  CHECK_THROWS_WITH(validate(o), Catch::Contains("samples = 0"));
  o = {};
  o.lambdas = {0.0};
  CHECK_THROWS_WITH(validate(o), Catch::Contains("lambdas contains 0"));
  CHECK_THROWS_WITH(make_system("henon", {}), Catch::Contains("unknown system 'henon'; known: toda"));
  CHECK_THROWS_WITH(toda(1), Catch::Contains("n = 1"));
  CHECK_THROWS_WITH(kdv(4), Catch::Contains("n = 4"));
  CHECK_THROWS_WITH(calogero_moser(3, 0.0), Catch::Contains("coupling = 0"));
  CHECK_THROWS_WITH(magnets(3, -1.0), Catch::Contains("trap = -1"));
}
