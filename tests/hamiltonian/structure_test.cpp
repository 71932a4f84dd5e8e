// SPDX-License-Identifier: MIT
// Exact conservation of the quadratic and linear impulses, and the odeint Stepper concept.
// (Order, symplecticity and reversibility of every registered scheme: schemes_test.cpp.)
#include <utility>  // before odeint: check_adapter.hpp uses std::pair without including it (Boost 1.74)
#include <boost/numeric/odeint/integrate/integrate_const.hpp>
#include <functional>

#include "hamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

using namespace tapdyn::hamiltonian;
using CM = CompositionMethod;

TEST_CASE("impulses: angular exactly under Gauss and the pair splitting, linear under every RK scheme", "[conformance]") {
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  const auto i0 = invariants(v, c.z);
  // Quadratic invariants are conserved exactly by Gauss methods (and by every pair flow);
  // what remains is round-off, ~√n·ε·|I| over n = 2000 steps ≈ 1e-14 (issue 6: 1e-12).
  constexpr double angular_tolerance = 1e-12;
  // Linear invariants are conserved by every Runge–Kutta method up to round-off.
  constexpr double linear_tolerance = 1e-13;
  auto check = [&](auto st, bool angular, const char* name) {
    const Eigen::VectorXd z = tapdyn::testing::run_steps(v, st, c.z, 0.01, 2000);
    const auto i1 = invariants(v, z);
    CAPTURE(name);
    if (angular) CHECK(std::abs(i1.angular[0] - i0.angular[0]) <= angular_tolerance * std::abs(i0.angular[0]));
    CHECK(std::abs(i1.linear[0] - i0.linear[0]) <= linear_tolerance);
    CHECK(std::abs(i1.linear[1] - i0.linear[1]) <= linear_tolerance);
  };
  check(GaussLegendre<1>{}, true, "gauss1");
  check(GaussLegendre<2>{}, true, "gauss2");
  check(GaussLegendre<3>{}, true, "gauss3");
  check(PairSplitting{}, true, "pair");
  check(Composition<PairSplitting>{CM::yoshida4}, true, "pair yoshida4");
  check(RungeKutta4{}, false, "rk4");
  check(DormandPrince5{}, false, "dopri5");
  // The BEC trap breaks translations, not rotations.
  const BecVortices b{{c.gamma, false}, 0.5, 3.0};
  PairSplitting ps;
  const Eigen::VectorXd zb = tapdyn::testing::run_steps(b, ps, c.z, 0.01, 2000);
  CHECK(std::abs(invariants(b, zb).angular[0] - i0.angular[0]) <= angular_tolerance * std::abs(i0.angular[0]));
}

TEST_CASE("odeint's integrate_const drives the steppers unchanged", "[conformance]") {
  namespace ode = boost::numeric::odeint;
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  Eigen::VectorXd a = c.z;
  GaussLegendre<2> gl;
  const auto steps = ode::integrate_const(gl, v, a, 0.0, 1.0, 0.01);
  CHECK(steps >= 99);
  GaussLegendre<2> own;
  const Eigen::VectorXd b = tapdyn::testing::run_steps(v, own, c.z, 0.01, static_cast<long long>(steps));
  CHECK((a - b).lpNorm<Eigen::Infinity>() <= 1e-14);
  CHECK(gl.order() == 4);
  CHECK(Composition<PairSplitting>{CM::yoshida6}.order() == 6);
}
