// SPDX-License-Identifier: MIT
#include <cmath>
#include <numbers>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;
using namespace tapdyn::analysis;
using namespace tapdyn::maps;

namespace {
/// Diagonal linear map: λ_i = ln|a_i| exactly.
struct Diagonal {
  using State = Eigen::Vector3d;
  Eigen::Vector3d a{2.0, 0.5, -0.25};
  State operator()(const State& x) const { return a.cwiseProduct(x); }
  Eigen::Matrix3d jacobian(const State&) const { return a.asDiagonal(); }
};
/// Hénon without its analytic Jacobian: exercises the finite-difference path.
struct HenonNoJacobian {
  using State = Eigen::Vector2d;
  HenonMap m;
  State operator()(const State& x) const { return m(x); }
};
}  // namespace

TEST_CASE("logistic r = 4: lambda = ln 2", "[physics]") {
  const auto r = lyapunov_spectrum(LogisticMap{.r = 4.0}, LogisticMap::State(0.3), {.iterations = 200000});
  REQUIRE(r.status == Status::ok);
  // Issue tolerance 1e-3; the run's own standard error is ~1e-5, so this is far from noise.
  CHECK_THAT(r.exponents(0), WithinAbs(std::log(2.0), 1e-3));
  CHECK(r.standard_errors(0) < 1e-3);
}

TEST_CASE("Henon a = 1.4, b = 0.3: Sprott's exponents and the exact sum", "[physics]") {
  const auto r = lyapunov_spectrum(HenonMap{}, HenonMap::State(0.1, 0.1), {.iterations = 1000000});
  REQUIRE(r.status == Status::ok);
  // 3e-3: the tolerance; covers Sprott's 5 digits plus ~4σ of our standard error (~4e-4).
  CHECK_THAT(r.exponents(0), WithinAbs(reference::henon_lambda1, 3e-3));
  CHECK_THAT(r.exponents(1), WithinAbs(reference::henon_lambda2, 3e-3));
  // Exact identity: Σ ln|R_ii| = ln|det J| = ln 0.3 each step; round-off ~1e-16 per step.
  CHECK_THAT(r.exponents.sum(), WithinAbs(std::log(0.3), 1e-10));
  CHECK_THAT(kaplan_yorke_dimension(r.exponents), WithinAbs(reference::henon_kaplan_yorke, 5e-3));
}

TEST_CASE("diagonal map: lambda_i = ln|a_i| to round-off", "[physics]") {
  const auto r = lyapunov_spectrum(Diagonal{}, Diagonal::State(1, 1, 1), {.iterations = 200, .transient = 0, .escape_radius = 1e300});
  REQUIRE(r.status == Status::ok);  // |x| grows like 2^200 ≈ 1.6e60: inside the escape radius
  CHECK_THAT(r.exponents(0), WithinAbs(std::log(2.0), 1e-14));
  CHECK_THAT(r.exponents(1), WithinAbs(std::log(0.5), 1e-14));
  CHECK_THAT(r.exponents(2), WithinAbs(std::log(0.25), 1e-14));
  CHECK(r.standard_errors.maxCoeff() < 1e-14);
}

namespace {
template <class M>
void check_sum_identity(const M& m, const typename M::State& x0, double log_det) {
  const auto r = lyapunov_spectrum(m, x0, {.iterations = 100000});
  REQUIRE(r.status == Status::ok);
  // Exact identity (QR: Π R_ii = det(J Q) = det J); 1e-10 is the round-off budget.
  CHECK_THAT(r.exponents.sum(), WithinAbs(log_det, 1e-10));
  // Plain summation of 1e5 equal terms ln|det J|: error <= n·ε·|ln det| ≈ 1e-11 (derived).
  CHECK_THAT(r.mean_log_det, WithinAbs(log_det, 1e5 * 2.3e-16 * std::max(1.0, std::abs(log_det))));
}
}  // namespace

TEST_CASE("maps with constant det J: lambda_1 + lambda_2 = ln|det J|", "[physics]") {
  SECTION("standard map (area preserving)") { check_sum_identity(StandardMap{.k = 2.0}, {1.0, 0.5}, 0.0); }
  SECTION("Holmes") { check_sum_identity(HolmesMap{.alpha = 0.8, .gamma = 8.0}, {1.0, 6.0}, std::log(0.8)); }
  SECTION("com-map") { check_sum_identity(ComMap{}, {1.0, 0.5}, std::log(ComMap{}.rho)); }
  SECTION("com-map, physical a = d") {
    const std::vector<Assignment> s{{"a", 0.002}};
    check_sum_identity(std::get<ComMap>(make_map("com-map", s)), {1.0, 0.5}, std::log(0.9));
  }
  SECTION("Lozi") { check_sum_identity(LoziMap{}, {0.1, 0.1}, std::log(0.5)); }
  SECTION("Ikeda") { check_sum_identity(IkedaMap{}, {0.1, 0.1}, 2 * std::log(0.9)); }
}

TEST_CASE("standard map K = 50: lambda_1 close to ln(K/2)", "[physics]") {
  const auto r = lyapunov_spectrum(StandardMap{.k = 50.0}, StandardMap::State(1.0, 0.5), {.iterations = 200000});
  REQUIRE(r.status == Status::ok);
  // ln(K/2) is the large-K asymptote (Chirikov 1979); its correction at K = 50 is O(1/K²)
  // below 0.01, so 0.03 (the tolerance) covers it and our ~1e-3 standard error.
  CHECK_THAT(r.exponents(0), WithinAbs(std::log(25.0), 0.03));
}

TEST_CASE("finite-difference Jacobians give the same exponents", "[physics]") {
  const LyapunovOptions o{.iterations = 20000};
  const auto a = lyapunov_spectrum(HenonMap{}, HenonMap::State(0.1, 0.1), o);
  const auto f = lyapunov_spectrum(HenonNoJacobian{}, HenonNoJacobian::State(0.1, 0.1), o);
  CHECK(f.jacobian == JacobianSource::finite_differences);
  // Chaotic orbits are identical (the map is the same); only J differs, by ~1e-10 relative,
  // which moves the exponents by about that much.
  CHECK((a.exponents - f.exponents).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("largest exponent alone equals the first of the spectrum", "[physics]") {
  const auto all = lyapunov_spectrum(HenonMap{}, HenonMap::State(0.1, 0.1), {.iterations = 50000});
  const auto one = lyapunov_spectrum(HenonMap{}, HenonMap::State(0.1, 0.1), {.iterations = 50000, .exponents = 1});
  REQUIRE(one.exponents.size() == 1);
  // Same orbit, same first column of Q up to sign: equal to round-off accumulation.
  CHECK_THAT(one.exponents(0), WithinAbs(all.exponents(0), 1e-12));
}

TEST_CASE("Kaplan-Yorke dimension of reference spectra", "[unit]") {
  CHECK(kaplan_yorke_dimension(Eigen::Vector3d(1, -1, -1)) == 2.0);
  CHECK(kaplan_yorke_dimension(Eigen::Vector3d(1, 1, -0.5)) == 3.0);
  CHECK(kaplan_yorke_dimension(Eigen::Vector2d(-0.1, -1)) == 0.0);
  CHECK(kaplan_yorke_dimension(Eigen::Vector2d(0.5, -1)) == 1.5);
}

TEST_CASE("Lyapunov: escape is a status and bad options are rejected", "[unit]") {
  const auto r = lyapunov_spectrum(LogisticMap{.r = 4.0}, LogisticMap::State(1.5), {.iterations = 1000});
  CHECK(r.status == Status::escaped);
  CHECK(r.exponents.size() == 0);
  CHECK_THROWS_WITH(lyapunov_spectrum(HenonMap{}, HenonMap::State(0, 0), {.iterations = 5, .blocks = 20}),
                    Catch::Contains("iterations = 5"));
  CHECK_THROWS_WITH(lyapunov_spectrum(HenonMap{}, HenonMap::State(0, 0), {.exponents = 3}),
                    Catch::Contains("exponents = 3"));
  CHECK_THROWS_AS(lyapunov_spectrum(HenonMap{}, HenonMap::State(0, 0), {.blocks = 1}), InvalidArgument);
}

TEST_CASE("Henon exponents to Sprott's digits with 1e7 iterations", "[.slow]") {
  const auto r = lyapunov_spectrum(HenonMap{}, HenonMap::State(0.1, 0.1), {.iterations = 10000000});
  REQUIRE(r.status == Status::ok);
  // Statistical: 4 standard errors of this run (~1.1e-4 each) plus Sprott's last digit (1e-5).
  CHECK_THAT(r.exponents(0), Catch::Matchers::WithinAbs(reference::henon_lambda1, 4 * r.standard_errors(0) + 1e-5));
  CHECK_THAT(r.exponents(1), Catch::Matchers::WithinAbs(reference::henon_lambda2, 4 * r.standard_errors(1) + 1e-5));
}
