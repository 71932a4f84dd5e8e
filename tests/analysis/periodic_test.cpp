// SPDX-License-Identifier: MIT
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/analysis/periodic.hpp"
#include "tapdyn/maps/catalogue.hpp"

using namespace tapdyn;
using namespace tapdyn::analysis;
using namespace tapdyn::maps;
using Catch::Matchers::WithinAbs;

namespace {
template <class M>
std::vector<typename M::State> grid_seeds(const M& m, int n) {
  const auto& e = info(AnyMap(m));
  std::vector<typename M::State> s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < (e.variables.size() > 1 ? n : 1); ++j) {
      typename M::State x;
      x(0) = e.ic_low[0] + (i + 0.5) / n * (e.ic_high[0] - e.ic_low[0]);
      if (x.size() > 1) x(1) = e.ic_low[1] + (j + 0.5) / n * (e.ic_high[1] - e.ic_low[1]);
      s.push_back(x);
    }
  return s;
}
}  // namespace

TEST_CASE("logistic r = 4: the number of orbits of each minimal period is exact", "[physics]") {
  // Conjugate to the doubling map: 2^p points of period dividing p; orbits of minimal period p
  // number (1/p) Σ_{d|p} μ(p/d) 2^d: 2, 1, 2, 3, 6, 9 for p = 1..6 (OEIS A001037).
  const int want[] = {2, 1, 2, 3, 6, 9};
  for (int p = 1; p <= 6; ++p) {
    CAPTURE(p);
    std::vector<LogisticMap::State> seeds;
    for (int i = 0; i <= 4000; ++i) seeds.emplace_back(i / 4000.0);
    const auto orbits = periodic_orbits(LogisticMap{.r = 4.0}, seeds, {.period = p});
    CHECK(static_cast<int>(orbits.size()) == want[p - 1]);
    for (const auto& o : orbits) {
      CHECK(o.residual <= 1e-12);  // the bound; Newton stops at 1e-13 relative
      // Multiplier of an orbit of the conjugate doubling map: ±2^p exactly, except the fixed
      // point x = 0 at the edge of the conjugacy x = sin²(πθ/2), where f'(0) = r = 4.
      if (o.points[0](0) == 0.0) {
        CHECK(o.multipliers(0).real() == 4.0);
        continue;
      }
      CHECK_THAT(std::abs(o.multipliers(0).real()), WithinAbs(std::pow(2.0, p), 1e-6 * std::pow(2.0, p)));
    }
  }
}

TEST_CASE("Henon periodic orbits: residuals, multipliers against finite differences", "[physics]") {
  const HenonMap m{};
  for (int p : {1, 2, 4, 6}) {
    CAPTURE(p);
    const auto orbits = periodic_orbits(m, grid_seeds(m, 30), {.period = p});
    REQUIRE(!orbits.empty());
    for (const auto& o : orbits) {
      CHECK(o.residual <= 1e-12);
      // Multipliers from central-difference Jacobians (good to ~1e-10 relative per factor)
      // agree with the analytic ones; 1e-6 relative allows for p factors of FD error.
      Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
      for (const auto& x : o.points) d = finite_difference_jacobian(m, x) * d;
      const auto fd = sorted_eigenvalues(d);
      for (int i = 0; i < 2; ++i) CHECK(std::abs(fd(i) - o.multipliers(i)) <= 1e-6 * std::max(1.0, std::abs(o.multipliers(i))));
      // Det of the monodromy is (−b)^p exactly (up to round-off).
      CHECK_THAT((o.multipliers(0) * o.multipliers(1)).real(), WithinAbs(std::pow(-m.b, p), 1e-9));
    }
  }
  // The two fixed points at a = 1.4 are both saddles.
  const auto fixed = periodic_orbits(m, grid_seeds(m, 30), {.period = 1});
  REQUIRE(fixed.size() == 2);
  for (const auto& o : fixed) CHECK(o.stability == Stability::saddle);
}

TEST_CASE("dedup: an orbit found from each of its points is one orbit", "[unit]") {
  const LogisticMap m{.r = 3.2};  // stable 2-cycle
  const double a = (m.r + 1 + std::sqrt((m.r - 3) * (m.r + 1))) / (2 * m.r);
  const double b = (m.r + 1 - std::sqrt((m.r - 3) * (m.r + 1))) / (2 * m.r);
  const std::vector<LogisticMap::State> seeds{LogisticMap::State(a + 1e-3), LogisticMap::State(b - 1e-3)};
  const auto orbits = periodic_orbits(m, seeds, {.period = 2});
  REQUIRE(orbits.size() == 1);
  CHECK(orbits[0].stability == Stability::sink);
  CHECK(orbits[0].points.size() == 2);
}

TEST_CASE("periodic orbits on the circle wrap into the fundamental domain", "[unit]") {
  const HolmesMap m{.alpha = 0.8, .gamma = 3.0};
  const double phi = 2 * std::numbers::pi - std::acos(-2 * std::numbers::pi * 0.2 / 3.0);
  const auto o = periodic_orbit(m, HolmesMap::State(phi + 2 * std::numbers::pi + 1e-3, 2 * std::numbers::pi), {.period = 1});
  REQUIRE(o.status == Status::ok);
  CHECK_THAT(o.points[0](0), WithinAbs(phi, 1e-12));
  CHECK(o.stability == Stability::sink);
}
