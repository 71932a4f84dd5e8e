// SPDX-License-Identifier: MIT
// tapdyn::app::compare on a tiny case: S(t) against an independent recomputation from the written
// files, and the m0 fit is a real minimum.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "support/catch.hpp"
#include "tapdyn/app/compare.hpp"
#include "tapdyn/core/error.hpp"

using namespace tapdyn;
using namespace tapdyn::app;
using Catch::Matchers::Contains;

namespace {

/// Three spheres, one tap a = d at t = 0, 0.08 s (the column leaves the floor and lands).
tapdyn::dem::DemCase tiny_case() {
  tapdyn::dem::DemCase c;
  c.n_spheres = 3;
  c.restitution = 0.9;
  c.floor = "single_tap";
  c.amplitude = 0.2;
  c.tap_start = 0.0;
  c.duration = 0.08;
  c.output_interval = 1e-3;
  return c;
}
BsrCaseOptions tiny_options() {
  BsrCaseOptions o;
  o.cells_per_radius = 2;
  o.height = 2.0;
  return o;
}

/// Numeric rows of a data file (lines not starting with '#').
std::vector<std::vector<double>> read_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> r;
    double x;
    while (s >> x) r.push_back(x);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("compare: S(t) equals an independent recomputation from the two written trajectory files", "[physics]") {
  const auto c = tiny_case();
  const Comparison r = compare(c, tiny_options(), M0FitOptions{});
  REQUIRE(r.bsr.status == tapdyn::Status::ok);
  const auto dir = std::filesystem::temp_directory_path() / ("tapdyn_compare_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  tapdyn::Provenance p{"compare-test", "test", {}, {}};
  {
    OutputSet set(dir.string(), comparison_files());
    write_comparison(c, r, p, set);
    set.commit();
  }
  const auto dem = read_rows(dir / "dem_trajectories.dat"), bsr = read_rows(dir / "bsr_markers.dat"),
             sep = read_rows(dir / "separation.dat");
  std::filesystem::remove_all(dir);
  REQUIRE(dem.size() == bsr.size());
  REQUIRE(sep.size() == dem.size());
  REQUIRE(dem.size() >= 81);  // t = 0, 0.001, ..., 0.08 (the DEM rounds the interval to its steps)
  double worst = 0.0, smax = 0.0;
  for (std::size_t i = 0; i < dem.size(); ++i) {
    REQUIRE(dem[i].size() == 4);   // t, y_1..y_3
    REQUIRE(bsr[i].size() == 5);   // t, floor_y, y_1..y_3
    CHECK(std::abs(dem[i][0] - bsr[i][0]) < 1e-12);
    double s = 0.0;
    for (std::size_t k = 0; k < 3; ++k) s = std::max(s, std::abs(dem[i][1 + k] - bsr[i][2 + k]));
    smax = std::max(smax, s);
    // The files hold shortest round-trip decimals: the recomputation agrees to round-off.
    worst = std::max({worst, std::abs(s - sep[i][1]), std::abs(s - r.separation[i])});
  }
  CAPTURE(smax, r.max_separation, worst);
  CHECK(worst < 1e-12);
  CHECK(std::abs(smax - r.max_separation) < 1e-12);
  CHECK(smax > 0.0);  // the two models differ: the check is not vacuous
}

TEST_CASE("compare: the fitted m0 is a real minimum of the misfit", "[physics]") {
  // A case with a known answer: a column on a fixed floor started from the linear profile (H) of
  // height N d (relax = false). (H) is the continuum equilibrium only at m0 = m0_hyd; at any other m0
  // the column expands or contracts and the markers leave the DEM's resting centres, so the misfit
  // has an interior minimum. (Measured at 0.44 m0_hyd, misfit 0.81 d: a 3-sphere column, 3 d tall,
  // is all edge for a kernel of reach 2d, where (H) is not the equilibrium.)
  auto c = tiny_case();
  c.floor = "fixed";
  c.duration = 0.1;
  M0FitOptions f;
  f.enabled = true;
  f.low = 0.3;
  f.high = 3.0;
  f.scan_points = 9;
  BsrCaseOptions o = tiny_options();
  o.relax = false;
  const Comparison r = compare(c, o, f);
  INFO(r.fit.message);
  REQUIRE(r.fit.status == tapdyn::Status::ok);
  // The misfit at m0·(1 ± δ) is no smaller: δ = 0.05 is well above the tolerance 1e-3 on ln m0.
  // Measured (2026-12-13, v_D = 0.1 cm/s): m0 3.92e5 -> 1.723e5 (12 Brent iterations), misfit 0.8130 d;
  // 0.8216 and 0.8289 at ∓5%.
  const auto dem_run = r.dem;
  const double at = misfit_at(c, o, dem_run, r.fit.m0);
  const double lo = misfit_at(c, o, dem_run, r.fit.m0 * 0.95);
  const double hi = misfit_at(c, o, dem_run, r.fit.m0 * 1.05);
  CAPTURE(r.fit.m0_start, r.fit.m0, at, lo, hi, r.fit.iterations, r.fit.evaluated_m0, r.fit.evaluated_misfit);
  CHECK(std::abs(at - r.fit.misfit) < 1e-12 * std::max(1.0, at));  // deterministic re-evaluation
  CHECK(at <= lo);
  CHECK(at <= hi);
  CHECK(std::abs(r.misfit - at) < 1e-12 * std::max(1.0, at));  // the reported comparison is at the fitted m0
}

TEST_CASE("compare refuses a case the BSR model does not support and a bad fit bracket", "[unit]") {
  auto c = tiny_case();
  c.initial_gap = 0.01;
  CHECK_THROWS_WITH(compare(c, tiny_options(), M0FitOptions{}), Contains("initial_gap"));
  M0FitOptions f;
  f.enabled = true;
  f.low = 2.0;
  CHECK_THROWS_WITH(compare(tiny_case(), tiny_options(), f), Contains("fit bracket"));
}
