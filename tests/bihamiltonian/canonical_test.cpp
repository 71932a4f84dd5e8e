// SPDX-License-Identifier: MIT
// Constant brackets (harmonic chain, lib/hamiltonian's vortices and magnets): Jacobi holds
// trivially; the known invariants are conserved; the vortex impulses are not all in involution.
#include <cmath>

#include "bihamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

using namespace tapdyn::bihamiltonian;
using tapdyn::testing::residual;
using tapdyn::testing::worst;

namespace {
constexpr double algebraic = 1e-12;  // round-off target (measured ≤ 1e-15)
constexpr double conserved = 1e-10;  // Gauss–Legendre s = 3 (measured ≤ 1e-14)
}  // namespace

TEST_CASE("canonical structures pass Jacobi trivially and conserve their invariants", "[physics]") {
  for (const auto& sys : {harmonic_chain(6), vortices(3), vortices(4), magnets(4)}) {
    CAPTURE(sys.name, sys.dimension);
    const auto r = run_checks(sys, {.samples = 10});
    INFO(format_report(r));
    REQUIRE(r.status == tapdyn::Status::ok);
    CHECK(r.failures == 0);
    CHECK(residual(r, "jacobi", "P0(analytic)") == 0.0);  // constant P: every term is exactly 0
    CHECK(worst(r, "skew") == 0.0);
    CHECK(worst(r, "involution") <= algebraic);
    CHECK(worst(r, "conservation") <= conserved);
  }
}

TEST_CASE("vortices: {Q, P} = sum of gamma, so the impulses are not in involution", "[physics]") {
  const auto sys = vortices(3);  // γ = 1, 1.25, 1.5
  const Eigen::VectorXd z = sys.sample(5);
  const Eigen::MatrixXd p = sys.structures[0].matrix(z);
  const double qp = gradient(sys.functions[2], z).dot(p * gradient(sys.functions[3], z));
  CHECK_THAT(qp, Catch::Matchers::WithinRel(3.75, 1e-15));  // Σγ exactly (up to one rounding per term)
  // And the weighted bracket reproduces lib/hamiltonian's vortex velocities.
  tapdyn::hamiltonian::PointVortices pv;
  pv.gamma = {1.0, 1.25, 1.5};
  Eigen::VectorXd f(6);
  pv(z, f, 0.0);
  CHECK((p * gradient(sys.functions[0], z) - f).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("magnets: the gradient of H from lib/hamiltonian's field matches central differences of H", "[unit]") {
  const auto sys = magnets(4, 0.3);
  const Eigen::VectorXd z = sys.sample(8);
  Function fd = sys.functions[0];
  fd.gradient = nullptr;
  const Eigen::VectorXd a = gradient(sys.functions[0], z), b = gradient(fd, z);
  CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-6 * (1.0 + a.cwiseAbs().maxCoeff()));  // house FD tolerance
}

TEST_CASE("magnets with a trap: the momentum is not conserved (an honest FAIL)", "[physics]") {
  const auto r = run_checks(magnets(4, 0.5), {.samples = 5});
  INFO(format_report(r));
  CHECK(residual(r, "conservation", "H|x'=P0.dH") <= conserved);
  CHECK(residual(r, "conservation", "M|x'=P0.dH") > 1e-3);
  CHECK(residual(r, "involution", "{H,M}_P0") > 1e-3);
}
