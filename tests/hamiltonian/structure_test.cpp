// SPDX-License-Identifier: MIT
// Conformance of every scheme: symplecticity (with RK4 as the negative control), time
// reversibility of the symmetric schemes, exact conservation of the quadratic and linear
// impulses, and the odeint Stepper concept.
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
using tapdyn::testing::step_jacobian;
using CM = CompositionMethod;

namespace {
// ‖MᵀΩM − Ω‖ ≤ 1e-9 (issue 6): the finite-difference Jacobian is good to ~1e-10 (support.hpp).
constexpr double symplectic_tolerance = 1e-9;
// RK4 must fail the same test clearly: a defect above 10× the tolerance. Its defect is
// O(h^5) per step: measured 9.3e-6 (vortices, h = 0.05) and 5.6e-8 (magnets, h = 0.1).
constexpr double rk4_defect_min = 10.0 * symplectic_tolerance;
// n steps there and back: round-off of ~n·1e-14 (house style); issue 6 asks for 1e-12 at n = 100.
constexpr double reversibility_tolerance = 1e-12;

template <class Sys, class Make>
double symplectic_defect(const Sys& s, Make make, const Eigen::VectorXd& z, double dt) {
  const Eigen::MatrixXd m = step_jacobian(s, make, z, dt);
  const Eigen::MatrixXd w = symplectic_form(s);
  return (m.transpose() * w * m - w).cwiseAbs().maxCoeff();
}

template <class Sys, class Stepper>
double round_trip(const Sys& s, Stepper st, const Eigen::VectorXd& z0, double dt, int n) {
  Eigen::VectorXd z = tapdyn::testing::run_steps(s, st, z0, dt, n);
  Stepper back = st;
  z = tapdyn::testing::run_steps(s, back, z, -dt, n);
  return (z - z0).lpNorm<Eigen::Infinity>();
}

PointMagnets magnets() { return PointMagnets{{1.0, 0.6, 1.4}, 2, 1.0}; }
Eigen::VectorXd magnet_state() {
  Eigen::VectorXd z(12);
  z << 1.0, 0.2, -0.7, 0.5, 0.1, -1.1, 0.3, -0.2, 0.1, 0.4, -0.5, 0.05;
  return z;
}
}  // namespace

TEST_CASE("every symplectic scheme satisfies MᵀΩM = Ω and RK4 does not", "[conformance]") {
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  const double dt = 0.05;
  CHECK(symplectic_defect(v, [] { return GaussLegendre<1>{}; }, c.z, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(v, [] { return GaussLegendre<2>{}; }, c.z, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(v, [] { return GaussLegendre<3>{}; }, c.z, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(v, [] { return Composition<ImplicitMidpoint>{CM::yoshida4}; }, c.z, dt) <=
        symplectic_tolerance);
  CHECK(symplectic_defect(v, [] { return PairSplitting{}; }, c.z, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(v, [] { return Composition<PairSplitting>{CM::yoshida6}; }, c.z, dt) <=
        symplectic_tolerance);
  const double rk4 = symplectic_defect(v, [] { return RungeKutta4{}; }, c.z, dt);
  CAPTURE(rk4);
  CHECK(rk4 > rk4_defect_min);

  const BecVortices b{{{1.0, -1.0, 0.5}, false}, 0.7, 2.0};
  Eigen::VectorXd zb(6);
  zb << 0.5, 0.1, -0.3, 0.6, 0.2, -0.7;
  CHECK(symplectic_defect(b, [] { return PairSplitting{}; }, zb, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(b, [] { return GaussLegendre<2>{}; }, zb, dt) <= symplectic_tolerance);
  CHECK(symplectic_defect(b, [] { return RungeKutta4{}; }, zb, dt) > rk4_defect_min);

  const auto m = magnets();
  const auto zm = magnet_state();
  const double h = 0.1;
  CHECK(symplectic_defect(m, [] { return DriftKick{}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return DriftKick{pefrl_coefficients()}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return DriftKick{blanes_moan_s6_coefficients()}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return Composition<DriftKick>{CM::kahan_li8}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return McLachlanRkn{}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return GaussLegendre<3>{}; }, zm, h) <= symplectic_tolerance);
  CHECK(symplectic_defect(m, [] { return RungeKutta4{}; }, zm, h) > rk4_defect_min);
}

TEST_CASE("symmetric schemes return to the start when h -> -h", "[conformance]") {
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  const double dt = 0.02;
  const int n = 100;
  CHECK(round_trip(v, GaussLegendre<1>{}, c.z, dt, n) <= reversibility_tolerance);
  CHECK(round_trip(v, GaussLegendre<2>{}, c.z, dt, n) <= reversibility_tolerance);
  CHECK(round_trip(v, GaussLegendre<3>{}, c.z, dt, n) <= reversibility_tolerance);
  CHECK(round_trip(v, PairSplitting{}, c.z, dt, n) <= reversibility_tolerance);
  CHECK(round_trip(v, Composition<PairSplitting>{CM::kahan_li6}, c.z, dt, n) <= reversibility_tolerance);
  CHECK(round_trip(v, Composition<ImplicitMidpoint>{CM::suzuki4}, c.z, dt, n) <= reversibility_tolerance);
  const BecVortices b{{c.gamma, false}, 0.5, 3.0};
  CHECK(round_trip(b, PairSplitting{}, c.z, dt, n) <= reversibility_tolerance);
  const auto m = magnets();
  CHECK(round_trip(m, DriftKick{}, magnet_state(), 0.05, n) <= reversibility_tolerance);
  CHECK(round_trip(m, DriftKick{pefrl_coefficients()}, magnet_state(), 0.05, n) <= reversibility_tolerance);
  CHECK(round_trip(m, DriftKick{blanes_moan_s6_coefficients()}, magnet_state(), 0.05, n) <= reversibility_tolerance);
  CHECK(round_trip(m, Composition<DriftKick>{CM::yoshida8}, magnet_state(), 0.05, n) <= reversibility_tolerance);
}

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
