// SPDX-License-Identifier: MIT
// Physics: Thomson N-gons and Havelock's instability, Aref's collapse, bounded energy errors,
// Stieltjes' Hermite equilibria of trapped magnets, BEC precession with an antivortex.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <numbers>

#include "hamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

using namespace tapdyn::hamiltonian;
using tapdyn::testing::run_steps;
using CM = CompositionMethod;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = std::numbers::pi;

double angle_of(const Eigen::VectorXd& z, int k) { return std::atan2(z(2 * k + 1), z(2 * k)); }

// Largest change of any pairwise distance relative to the initial shape, in units of R.
double shape_deviation(const Eigen::VectorXd& z, const Eigen::VectorXd& z0) {
  const int n = static_cast<int>(z.size() / 2);
  double d = 0.0;
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) {
      const double a = std::hypot(z(2 * k) - z(2 * j), z(2 * k + 1) - z(2 * j + 1));
      const double b = std::hypot(z0(2 * k) - z0(2 * j), z0(2 * k + 1) - z0(2 * j + 1));
      d = std::max(d, std::abs(a - b));
    }
  return d;
}

// max |H(t) − H(0)| over the first `steps` steps.
template <class Sys, class Stepper>
std::vector<double> energy_error_envelope(const Sys& s, Stepper st, Eigen::VectorXd z, double dt, long long steps) {
  const double h0 = hamiltonian(s, z);
  std::vector<double> env;
  double m = 0.0;
  for (long long i = 0; i < steps; ++i) {
    st.do_step(s, z, static_cast<double>(i) * dt, dt);
    m = std::max(m, std::abs(hamiltonian(s, z) - h0));
    env.push_back(m);
  }
  return env;
}
}  // namespace

TEST_CASE("Thomson N-gon rotates rigidly at (N-1)γ/(2R²)", "[physics]") {
  for (int n = 2; n <= 8; ++n) {
    for (bool kirchhoff : {false, true}) {
      const double radius = 1.3, gamma = 0.8;
      const auto c = ngon(n, radius, gamma);
      const PointVortices v{c.gamma, kirchhoff};
      const double omega = v.coupling() * (n - 1) * gamma / (2.0 * radius * radius);
      // One tenth of a turn with Gauss–Legendre s = 3 (error ~ (Ωh)^6 ≈ 1e-18 per step).
      const double t = 0.2 * pi / omega;
      GaussLegendre<3> gl;
      const Eigen::VectorXd z = run_steps(v, gl, c.z, t / 200.0, 200);
      CAPTURE(n, kirchhoff);
      // The angle is good to round-off: 1e-12 rad over 200 steps (derived from √n·ε·Ω t ×100).
      CHECK_THAT(angle_of(z, 0), WithinAbs(omega * t, 1e-12));
      CHECK(shape_deviation(z, c.z) <= 1e-12);
    }
  }
}

// Largest shape deviation of the N-gon over `periods` rotation periods (pair splitting
// composed to order 4, 64 steps per period).
double ngon_shape_worst(int n, int periods) {
  const auto c = ngon(n);
  const PointVortices v{c.gamma, false};
  const double period = 2.0 * pi / ((n - 1) / 2.0);
  const long long per_period = 64;
  Composition<PairSplitting> st{CM::yoshida4};
  Eigen::VectorXd z = c.z;
  double worst = 0.0;
  for (int p = 0; p < periods; ++p) {
    z = run_steps(v, st, z, period / static_cast<double>(per_period), per_period);
    worst = std::max(worst, shape_deviation(z, c.z));
  }
  return worst;
}

// Linearly stable (Thomson): the splitting's O((Ωh)^4) shape error stays bounded instead of
// growing. Measured worst deviations after 10^3 / 10^4 periods: N = 3: 2.9e-9 / 2.9e-8,
// N = 4: 1.5e-6 / 1.7e-6, N = 5: 1.7e-5 / 1.8e-5, N = 6: 7.5e-5 / 8.5e-5. Bound: ×3 the
// worst (empirical, 2026-12-13, GCC 12 x86-64). About 4 s in the ci build.
constexpr double ngon_shape_tolerance = 3e-4;

TEST_CASE("N-gons with N <= 6 keep their shape for 10^4 rotation periods", "[physics]") {
  for (int n = 3; n <= 6; ++n) {
    const double worst = ngon_shape_worst(n, 10000);
    CAPTURE(n, worst);
    CHECK(worst <= ngon_shape_tolerance);
  }
}

TEST_CASE("the 8-gon's m = 4 mode grows at Havelock's rate", "[physics]") {
  // Havelock (1931), seed units: λ_m² = (γ/(2R²))² m(N−m)[m(N−m) − 2(N−1)]; N = 8, m = 4:
  // λ = (1/2)√(16·2) = 2√2 for γ = R = 1. An alternating radial perturbation is pure m = 4.
  const int n = 8;
  auto c = ngon(n);
  const double eps = 1e-10;
  for (int k = 0; k < n; ++k) c.z.segment(2 * k, 2) *= 1.0 + eps * (k % 2 == 0 ? 1.0 : -1.0);
  const PointVortices v{c.gamma, false};
  const double lambda = 2.0 * std::sqrt(2.0);
  GaussLegendre<3> gl;
  Eigen::VectorXd z = c.z;
  const double dt = 0.002;
  std::vector<double> ts, ls;
  for (int i = 1; i <= 5000; ++i) {
    gl.do_step(v, z, 0.0, dt);
    double dev = 0.0;
    for (int k = 0; k < n; ++k) dev += std::abs(z.segment(2 * k, 2).norm() - 1.0);
    // Fit where the growing mode dominates the decaying one and stays linear.
    if (dev > 1e-8 && dev < 1e-4) {
      ts.push_back(i * dt);
      ls.push_back(std::log(dev));
    }
  }
  REQUIRE(ts.size() > 100);
  const double nt = static_cast<double>(ts.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    st += ts[i];
    sl += ls[i];
    stt += ts[i] * ts[i];
    stl += ts[i] * ls[i];
  }
  const double rate = (nt * stl - st * sl) / (nt * stt - st * st);
  CAPTURE(rate, lambda);
  // The fitted slope carries the decaying mode's tail and O(dev) nonlinearity: 1% (empirical).
  CHECK_THAT(rate, WithinRel(lambda, 0.01));
}

TEST_CASE("three-vortex collapse follows the closed form to 1e-8 up to 0.9τ", "[physics]") {
  const tapdyn::testing::CollapseSolution c;
  CHECK_THAT(c.tau, WithinRel(3.0 / std::sqrt(2.0), 1e-14));
  const double t_end = 0.9 * c.tau;
  const int chunks = 9, per_chunk = 2000;
  const double dt = t_end / (chunks * per_chunk);
  auto check = [&](auto st, const char* name) {
    Eigen::VectorXd z = c.z0;
    double worst = 0.0;
    for (int i = 1; i <= chunks; ++i) {
      z = run_steps(c.sys, st, z, dt, per_chunk);
      worst = std::max(worst, (z - c.at(i * per_chunk * dt)).lpNorm<Eigen::Infinity>());
    }
    CAPTURE(name, worst);
    CHECK(worst <= 1e-8);  // issue 6
  };
  check(GaussLegendre<3>{}, "gauss3");
  check(Composition<PairSplitting>{CM::yoshida6}, "pair yoshida6");
}

TEST_CASE("symplectic schemes keep the energy error bounded, RK4's grows", "[physics]") {
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  const long long t_steps = 2000;  // T = 20 time units, many turns of the fastest pair
  const double dt = 0.01;
  auto ratio = [&](auto st) {
    const auto env = energy_error_envelope(v, st, c.z, dt, 10 * t_steps);
    return env.back() / env[static_cast<std::size_t>(t_steps - 1)];
  };
  CHECK(ratio(PairSplitting{}) < 2.0);
  CHECK(ratio(GaussLegendre<2>{}) < 2.0);
  CHECK(ratio(Composition<PairSplitting>{CM::yoshida4}) < 2.0);
  const double rk = ratio(RungeKutta4{});
  CAPTURE(rk);
  CHECK(rk > 5.0);  // linear drift would give 10
}

TEST_CASE("bounded energy error over 10^6 steps", "[.slow]") {
  const auto c = tapdyn::testing::four_vortices();
  const PointVortices v{c.gamma, false};
  const auto env = energy_error_envelope(v, PairSplitting{}, c.z, 0.01, 1000000);
  CHECK(env.back() / env[99999] < 2.0);
}

TEST_CASE("trapped magnets: equilibria at the zeros of H_N, frequencies sqrt(1..N)", "[physics]") {
  for (int n = 1; n <= 8; ++n) {
    // Zeros of the physicists' Hermite H_N: eigenvalues of the Jacobi matrix with
    // off-diagonal √(k/2) (Golub & Welsch, Math. Comp. 23, 221 (1969)).
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
    for (int k = 1; k < n; ++k) j(k, k - 1) = j(k - 1, k) = std::sqrt(k / 2.0);
    const Eigen::VectorXd zeros = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(j).eigenvalues();
    const PointMagnets m{std::vector<double>(static_cast<std::size_t>(n), 1.0), 1, 1.0};
    Eigen::VectorXd a(n);
    m.acceleration(zeros, a);
    CAPTURE(n);
    CHECK(a.lpNorm<Eigen::Infinity>() <= 1e-10);  // issue 6; round-off is ~N·ε/min gap ≈ 1e-14
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(potential_hessian(m, zeros)).eigenvalues();
    for (int k = 0; k < n; ++k) CHECK_THAT(std::sqrt(eig(k)), WithinAbs(std::sqrt(k + 1.0), 1e-10));
  }
}

TEST_CASE("trapped magnets oscillate at sqrt(k) in the integrated dynamics", "[physics]") {
  // Displace the N = 3 equilibrium along the Hessian eigenvector of eigenvalue 3 (the
  // "breathing" mode is k = 2; k = 3 here) and check x(t) returns after one period 2π/√3.
  const int n = 3;
  const double r = std::sqrt(1.5);
  Eigen::VectorXd q(n);
  q << -r, 0.0, r;
  const PointMagnets m{{1.0, 1.0, 1.0}, 1, 1.0};
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(potential_hessian(m, q));
  Eigen::VectorXd z(2 * n);
  const double eps = 1e-6;
  z << q + eps * es.eigenvectors().col(2), Eigen::VectorXd::Zero(n);
  const double period = 2.0 * pi / std::sqrt(3.0);
  GaussLegendre<3> gl;
  const Eigen::VectorXd z1 = run_steps(m, gl, z, period / 400.0, 400);
  // Returns up to the O(ε²) anharmonic shift: |Δ| ≲ ε² = 1e-12 relative to ε (derived).
  CHECK((z1 - z).lpNorm<Eigen::Infinity>() <= 1e-3 * eps);
}

TEST_CASE("BEC: a single vortex precesses at γω0/(1 - r²/R²), an antivortex backwards", "[physics]") {
  for (double g : {1.0, -1.0, 2.0}) {
    const BecVortices b{{{g}, false}, 0.7, 1.5};
    Eigen::VectorXd z(2);
    z << 0.6, 0.0;
    const double rate = g * 0.7 / (1.0 - 0.36 / 2.25), t = 0.5;
    PairSplitting ps;
    const Eigen::VectorXd a = run_steps(b, ps, z, t / 50.0, 50);
    GaussLegendre<3> gl;
    const Eigen::VectorXd c = run_steps(b, gl, z, t / 50.0, 50);
    CAPTURE(g);
    CHECK_THAT(angle_of(a, 0), WithinAbs(rate * t, 1e-14));  // the trap piece is exact
    CHECK_THAT(angle_of(c, 0), WithinAbs(rate * t, 1e-12));
    CHECK_THAT(a.norm(), WithinAbs(0.6, 1e-14));  // 50 rotations, each rounding ~ε|z|
  }
}

TEST_CASE("BEC: the γ² trap term makes a vortex-antivortex system conservative", "[physics]") {
  const BecVortices b{{{1.0, -1.0, 1.0}, false}, 0.4, 2.0};
  Eigen::VectorXd z(6);
  z << 0.5, 0.2, -0.4, 0.3, 0.1, -0.8;
  // H with Φ = Σ γ_k^p (ω0R²/2) log(1 − r_k²/R²) for p = 1: the equations of motion are
  // the same, so this "H" is not conserved: the negative control for the choice p = 2.
  auto h_first_power = [&](const Eigen::VectorXd& s) {
    double h = hamiltonian(b.vortices, s);
    for (int k = 0; k < 3; ++k)
      h += 0.5 * b.vortices.gamma[static_cast<std::size_t>(k)] * b.omega0 * 4.0 * std::log1p(-s.segment(2 * k, 2).squaredNorm() / 4.0);
    return h;
  };
  const double h0 = hamiltonian(b, z), w0 = h_first_power(z);
  GaussLegendre<3> gl;
  double drift = 0.0, wrong = 0.0;
  for (int i = 0; i < 100; ++i) {
    z = run_steps(b, gl, z, 0.01, 20);
    drift = std::max(drift, std::abs(hamiltonian(b, z) - h0));
    wrong = std::max(wrong, std::abs(h_first_power(z) - w0));
  }
  CAPTURE(drift, wrong);
  // Gauss s = 3: bounded energy error; measured 1.24e-12 over t = 20 (empirical ×8, 2026-12-13).
  CHECK(drift <= 1e-11);
  CHECK(wrong > 1e-3);
}
