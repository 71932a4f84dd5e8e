// SPDX-License-Identifier: MIT
#include <vector>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/henon.hpp"

using Catch::Matchers::WithinAbs;
using namespace tapdyn;
using namespace tapdyn::analysis;

TEST_CASE("correlation dimension options and input are validated", "[unit]") {
  CHECK_THROWS_WITH(validate(CorrelationDimensionOptions{.radii = 2}), Catch::Contains("radii"));
  CHECK_THROWS_WITH(validate(CorrelationDimensionOptions{.fit_max_fraction = 0.0}), Catch::Contains("fit_max_fraction"));
  CHECK_THROWS_AS(correlation_dimension({Eigen::VectorXd::Zero(2)}), InvalidArgument);
  CHECK_THROWS_AS(correlation_dimension({Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3)}), InvalidArgument);
}

TEST_CASE("correlation dimension of points on a segment is 1", "[unit]") {
  std::vector<Eigen::VectorXd> pts;
  for (int i = 0; i < 2000; ++i) pts.push_back(Eigen::Vector2d(0.37 * i / 2000.0, 0.5 * i / 2000.0));
  const auto r = correlation_dimension(pts, {.r_max_fraction = 0.05});
  REQUIRE(r.status == Status::ok);
  CAPTURE(r.dimension, r.fit_r_min, r.fit_r_max);
  // Uniform grid on a segment: C(r) = 2r/L − (r/L)² exactly up to lattice steps; for
  // r/L <= 0.05 the slope is 1 − O(r/L) ≈ 0.97–1.
  CHECK_THAT(r.dimension, WithinAbs(1.0, 0.03));
}

TEST_CASE("Henon attractor: correlation dimension 1.21", "[physics]") {
  const maps::HenonMap h{};
  Eigen::Vector2d x(0.1, 0.1);
  for (int i = 0; i < 1000; ++i) x = h(x);
  std::vector<Eigen::VectorXd> pts;
  for (int i = 0; i < 20000; ++i) {
    x = h(x);
    pts.emplace_back(x);
  }
  const auto r = correlation_dimension(pts);
  REQUIRE(r.status == Status::ok);
  CAPTURE(r.dimension, r.standard_error, r.fit_r_min, r.fit_r_max);
  // Grassberger & Procaccia, Physica D 9, 189 (1983): 1.21 ± 0.01; issue tolerance 0.05
  // allows for the finite sample (2·10⁴ points) and the automatic choice of fit window: the
  // local slope of the Hénon attractor oscillates by about ±0.04 inside the window (lacunarity),
  // much more than the fit's own standard error (docs/poincare.md: measured 1.198 ± 0.003).
  CHECK_THAT(r.dimension, WithinAbs(reference::henon_correlation_dimension, 0.05));
  // The window obeys the selection rules: enough pairs, below fit_max_fraction of the diagonal.
  const CorrelationDimensionOptions o{};
  CHECK(r.pairs[static_cast<std::size_t>(r.fit_begin)] >= o.min_pairs);
  CHECK(r.fit_r_max <= o.fit_max_fraction * r.radius.back() / o.r_max_fraction * (1 + 1e-12));
}
