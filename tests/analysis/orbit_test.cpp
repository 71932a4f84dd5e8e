// SPDX-License-Identifier: MIT
#include <Eigen/Eigenvalues>
#include <numbers>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"

using namespace tapdyn;
using namespace tapdyn::analysis;
using namespace tapdyn::maps;
constexpr double pi = std::numbers::pi;

namespace {
/// Rotation by 2π/p on the circle, in [0, 2π): exact period p, points that straddle 0.
struct Rotation {
  using State = Eigen::Matrix<double, 1, 1>;
  int p = 3;
  State operator()(const State& x) const { return State(wrap(x(0) + 2 * pi / p, 2 * pi)); }
  State periods() const { return State(2 * pi); }
};
}  // namespace

TEST_CASE("period detection is modulo the circle coordinates", "[unit]") {
  for (int p : {1, 2, 3, 7}) {
    // Start 1e-17 below 2π: the orbit hits values on both sides of the cut at 0.
    const auto r = orbit(Rotation{p}, Rotation::State(2 * pi - 1e-15), {.transient = 10, .record = 50});
    REQUIRE(r.status == Status::ok);
    CHECK(r.period == p);
  }
  // A quasi-periodic rotation (golden angle) has no period up to max_period.
  struct Golden {
    using State = Eigen::Matrix<double, 1, 1>;
    State operator()(const State& x) const { return State(wrap(x(0) + 2 * pi * 0.6180339887498949, 2 * pi)); }
    State periods() const { return State(2 * pi); }
  };
  CHECK(orbit(Golden{}, Golden::State(0.0), {.transient = 0, .record = 200}).period == 0);
}

TEST_CASE("orbits that escape or turn non-finite report it and keep no points", "[unit]") {
  const auto r = orbit(LogisticMap{.r = 4.0}, LogisticMap::State(1.5), {.transient = 100, .record = 10});
  CHECK(r.status == Status::escaped);
  CHECK(r.points.empty());
  CHECK(r.message.find("escaped at iteration") != std::string::npos);
  const auto b = orbit(BouncingBallMap{}, BouncingBallMap::State(0.0, 1.0), {.transient = 0, .record = 10});
  CHECK(b.status == Status::non_finite);
  CHECK(b.points.empty());
  CHECK_THROWS_AS(validate(OrbitOptions{.record = 0}), InvalidArgument);
  CHECK_THROWS_AS(validate(OrbitOptions{.transient = -1}), InvalidArgument);
  CHECK_THROWS_AS(validate(OrbitOptions{.period_tolerance = 0}), InvalidArgument);
}

TEST_CASE("Holmes map: the n = 1 period-1 orbit is a sink exactly inside its interval", "[physics]") {
  const double alpha = 0.8;
  const double lo = reference::holmes_sink_lower(alpha, 1), hi = reference::holmes_sink_upper(alpha, 1);
  // Linear stability from the analytic Jacobian at the analytic fixed point: inside the
  // interval both multipliers lie inside the unit circle; just outside one leaves it.
  auto multipliers_inside = [&](double gamma) {
    const HolmesMap m{.alpha = alpha, .gamma = gamma};
    const double phi = 2 * pi - std::acos(-2 * pi * (1 - alpha) / gamma);
    const Eigen::Matrix2d j = m.jacobian(HolmesMap::State(phi, 2 * pi));
    return j.eigenvalues().cwiseAbs().maxCoeff() < 1.0;
  };
  for (double t : {0.01, 0.25, 0.5, 0.75, 0.99}) CHECK(multipliers_inside(lo + t * (hi - lo)));
  CHECK_FALSE(multipliers_inside(hi * 1.001));
}
