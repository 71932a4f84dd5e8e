// SPDX-License-Identifier: MIT
// Systems: validation, singularities, vector fields against their Hamiltonians, invariants,
// thread-count independence.
#include <omp.h>

#include "hamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/hamiltonian/integrate.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"

using namespace tapdyn::hamiltonian;
using Catch::Matchers::Contains;

namespace {
// γ_k ż_k against the central-difference gradient of H: γ_k ẋ_k = ∂H/∂y_k, γ_k ẏ_k = −∂H/∂x_k.
// Step 1e-6, so the difference error is ~1e-12·|H'''| + ε|H|/1e-6 ≈ 1e-9; tolerance 1e-7 (derived, ×100).
template <class Sys>
void check_field_is_hamiltonian(const Sys& s, const Eigen::VectorXd& z, const Eigen::MatrixXd& omega) {
  Eigen::VectorXd f;
  s(z, f, 0.0);
  Eigen::VectorXd grad(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp(i) += 1e-6;
    zm(i) -= 1e-6;
    grad(i) = (hamiltonian(s, zp) - hamiltonian(s, zm)) / 2e-6;
  }
  // Hamilton's equations in the weighted form: Ω f = −∇H (canonical Ω = [[0, I], [−I, 0]]).
  const Eigen::VectorXd lhs = -(omega * f);
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    CAPTURE(i);
    CHECK_THAT(lhs(i), Catch::Matchers::WithinAbs(grad(i), 1e-7));
  }
}
}  // namespace

TEST_CASE("vector fields are Hamilton's equations of H with the weighted form", "[unit]") {
  const auto c = tapdyn::testing::four_vortices();
  SECTION("vortices, seed and Kirchhoff units") {
    for (bool k : {false, true}) {
      PointVortices s{c.gamma, k};
      check_field_is_hamiltonian(s, c.z, symplectic_form(s));
    }
  }
  SECTION("BEC vortices with an antivortex") {
    BecVortices s{{c.gamma, false}, 0.8, 2.0};
    check_field_is_hamiltonian(s, c.z, symplectic_form(s));
  }
  SECTION("magnets in R^1, R^2, R^3 with and without trap") {
    for (int d = 1; d <= 3; ++d)
      for (double trap : {0.0, 1.0}) {
        PointMagnets m{{1.0, 2.0, 0.5}, d, trap};
        Eigen::VectorXd z(m.dimension());
        for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = std::sin(1.7 * static_cast<double>(i) + 0.3);
        CAPTURE(d, trap);
        check_field_is_hamiltonian(m, z, symplectic_form(m));
      }
  }
}

TEST_CASE("invariants and which ones each system conserves", "[unit]") {
  PointVortices v{{1.0, 2.0}, false};
  Eigen::VectorXd z(4);
  z << 1.0, 0.0, 0.0, 2.0;
  const auto inv = invariants(v, z);
  CHECK(inv.linear[0] == 1.0);
  CHECK(inv.linear[1] == 4.0);
  CHECK(inv.angular[0] == 9.0);
  CHECK_THAT(inv.energy, Catch::Matchers::WithinRel(-2.0 * std::log(std::sqrt(5.0)), 1e-15));
  CHECK(conserved(v).linear);
  CHECK_FALSE(conserved(BecVortices{v, 1.0, 3.0}).linear);
  CHECK_FALSE(conserved(PointMagnets{{1.0}, 2, 1.0}).linear);
  CHECK(conserved(PointMagnets{{1.0}, 2, 1.0}).angular);
  CHECK_FALSE(conserved(PointMagnets{{1.0}, 1, 0.0}).angular);
  CHECK_THROWS_WITH(centre_of_vorticity(PointVortices{{1.0, -1.0}, false}, z), Contains("sum(gamma) = 0"));
}

TEST_CASE("bad systems and singular states are named", "[unit]") {
  CHECK_THROWS_WITH(validate(PointVortices{{1.0, 0.0}, false}), Contains("gamma[1] = 0"));
  CHECK_THROWS_WITH(validate(PointMagnets{{1.0}, 4, 0.0}), Contains("space_dimension = 4"));
  CHECK_THROWS_WITH(validate(BecVortices{{{1.0}, false}, 1.0, -1.0}), Contains("radius = -1"));
  PointVortices v{{1.0, 1.0, 1.0}, false};
  Eigen::VectorXd z(6);
  z << 0.0, 0.0, 1.0, 0.0, 1.0, 0.0;
  const auto m = singularity(v, z);
  REQUIRE(m);
  CHECK_THAT(*m, Contains("vortices 1 and 2 coincide"));
  GaussLegendre<2> gl;
  CHECK_THROWS_WITH(integrate(v, gl, z, {}), Contains("vortices 1 and 2 coincide"));
  BecVortices b{{{1.0}, false}, 1.0, 1.0};
  Eigen::VectorXd out(2);
  out << 1.5, 0.0;
  REQUIRE(singularity(b, out));
  CHECK_THAT(*singularity(b, out), Contains("vortex 0 at r = 1.5"));
  CHECK_THROWS_WITH(integrate(v, gl, Eigen::VectorXd::Zero(4), {}), Contains("needs 6"));
  CHECK_THROWS_WITH(integrate(v, gl, z, {.dt = 0.0}), Contains("dt = 0"));
}

TEST_CASE("failures during a run are statuses naming the step, never NaN output", "[unit]") {
  SECTION("the Gauss solver does not converge for a step far beyond its contraction limit") {
    PointVortices v{{1.0, 1.0}, false};
    Eigen::VectorXd z(4);
    z << 0.0, 0.0, 0.01, 0.0;  // rotation rate 2/0.01² = 2e4: h·|f'| ≫ 1 for dt = 1
    GaussLegendre<2> gl;
    const auto r = integrate(v, gl, z, {.dt = 1.0, .steps = 3});
    CHECK(r.status == tapdyn::Status::not_converged);
    CHECK_THAT(r.message, Contains("step 1"));
    CHECK(r.steps_done == 0);
  }
  SECTION("an RK4 step throws a BEC vortex out of the condensate") {
    BecVortices b{{{1.0}, false}, 1.0, 1.0};
    Eigen::VectorXd z(2);
    z << 0.99, 0.0;  // precession 50: an RK4 step of 0.1 overshoots the circle |z| = R
    RungeKutta4 rk;
    const auto r = integrate(b, rk, z, {.dt = 0.1, .steps = 5});
    CHECK(r.status == tapdyn::Status::non_finite);
    CHECK_THAT(r.message, Contains("step 1") && Contains("vortex 0"));
    for (const auto& s : r.states) CHECK(s.allFinite());
  }
}

TEST_CASE("interaction sums do not depend on the number of threads", "[unit]") {
  const auto c = random_vortices(600, 7);
  PointVortices v{c.gamma, false};
  Eigen::VectorXd f1, f2;
  omp_set_num_threads(1);
  v(c.z, f1, 0.0);
  const double h1 = hamiltonian(v, c.z);
  omp_set_num_threads(2);
  v(c.z, f2, 0.0);
  const double h2 = hamiltonian(v, c.z);
  CHECK(f1 == f2);  // bit-reproducibility: each element is summed by one thread in a fixed order
  CHECK(h1 == h2);
}

TEST_CASE("a whole Gauss-Legendre run does not depend on the number of threads", "[unit]") {
  const auto c = random_vortices(300, 11);  // above the OpenMP threshold of 128 particles
  const PointVortices v{c.gamma, false};
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    GaussLegendre<2> gl;
    Eigen::VectorXd z = c.z;
    for (int i = 0; i < 5; ++i) gl.do_step(v, z, 0.0, 1e-4);
    return z;
  };
  const Eigen::VectorXd a = run(1), b = run(2);
  CHECK(a == b);
}
