// SPDX-License-Identifier: MIT
// tapdyn validate's chain: flip brackets and their refinement against a flip known in closed form,
// continuation in a physical parameter, the unit-aware range parser, bad input, and the chain end to
// end on a small case (library and CLI).
#include <cmath>
#include <filesystem>
#include <numbers>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "tapdyn/analysis/sequence_period.hpp"
#include "tapdyn/app/continuation.hpp"
#include "tapdyn/app/validate.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/com_map.hpp"
#include "support/run.hpp"

using namespace tapdyn;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace fs = std::filesystem;

namespace {
/// Period of the com-map's orbit from near (pi/2, 0) at gamma: its fixed point (pi/2, 0) has trace
/// 1 + rho - gamma and det rho, so it flips exactly at gamma = 2 (1 + rho) (docs/models.md).
int com_period(double gamma) {
  maps::ComMap m;
  m.gamma = gamma;
  Eigen::Vector2d x(std::numbers::pi / 2 + 1e-3, 1e-3);
  for (int k = 0; k < 20000; ++k) x = m(x);
  // Period by absolute comparison (the fixed point's v = 0 carries round-off of 1e-16).
  std::vector<Eigen::Vector2d> xs;
  for (int k = 0; k < 64; ++k) {
    xs.push_back(x);
    x = m(x);
  }
  for (int p = 1; p <= 8; ++p) {
    bool ok = true;
    for (std::size_t n = xs.size() - 3 * p - p; n + p < xs.size(); ++n) ok = ok && (xs[n + p] - xs[n]).cwiseAbs().maxCoeff() < 1e-6;
    if (ok) return p;
  }
  return 0;
}
}  // namespace

TEST_CASE("first_flip_bracket on sequences built by hand", "[unit]") {
  const std::vector<double> v{1, 2, 3, 4, 5, 6};
  auto b = app::first_flip_bracket(v, {1, 1, 0, 0, 2, 2});
  REQUIRE(b.found);
  CHECK(b.lower == 2);
  CHECK(b.upper == 3);
  b = app::first_flip_bracket(v, {1, 1, 1, 2, 4, 0});
  REQUIRE(b.found);
  CHECK(b.lower == 3);
  CHECK(b.upper == 4);
  CHECK_FALSE(app::first_flip_bracket(v, {2, 2, 1, 1, 0, 0}).found);  // period 2 before any period 1
  CHECK_FALSE(app::first_flip_bracket(v, {1, 1, 1, 1, 1, 1}).found);
  // A failed run (-1) is no side of the bracket: the upper end is the next run that did not fail.
  b = app::first_flip_bracket(v, {1, 1, -1, -1, 2, 2});
  REQUIRE(b.found);
  CHECK(b.lower == 2);
  CHECK(b.upper == 5);
  CHECK_FALSE(app::first_flip_bracket(v, {1, -1, -1, -1, -1, -1}).found);
}

TEST_CASE("refine_flip skips runs that failed", "[unit]") {
  // True loss of period 1 at x = 0.5; runs in (0.3, 0.34) fail. A failed run counted as "not period 1"
  // would move the upper end below the flip (round 2 evaluates 0.3125).
  const auto periods = [](const std::vector<double>& xs) {
    std::vector<int> out;
    for (double x : xs) out.push_back(x > 0.3 && x < 0.34 ? -1 : (x < 0.5 ? 1 : 2));
    return out;
  };
  const auto f = app::refine_flip(periods, 0.0, 1.0, 1e-3, 3, 40);
  CHECK(f.lower <= 0.5);
  CHECK(f.upper >= 0.5);
  CHECK(f.upper - f.lower <= 1e-3 * f.upper);
  // Every interior value failing stops the refinement after that round (no run is repeated).
  const auto all_fail = [](const std::vector<double>& xs) { return std::vector<int>(xs.size(), -1); };
  const auto g = app::refine_flip(all_fail, 0.0, 1.0, 1e-3, 3, 40);
  CHECK(g.rounds == 1);
  CHECK(g.lower == 0.0);
  CHECK(g.upper == 1.0);
}

TEST_CASE("refine_flip locates the com-map's flip at gamma = 2 (1 + rho) from a coarse bracket", "[physics]") {
  const double exact = 2 * (1 + 0.9);
  std::vector<double> grid;
  std::vector<int> ps;
  for (int k = 0; k <= 10; ++k) {
    grid.push_back(3.05 + 0.1 * k);  // no grid value on the flip itself
    ps.push_back(com_period(grid.back()));
  }
  const auto b = app::first_flip_bracket(grid, ps);
  REQUIRE(b.found);
  CHECK(b.lower < exact);
  CHECK(b.upper > exact);
  int calls = 0;
  const auto periods = [&](const std::vector<double>& xs) {
    ++calls;
    std::vector<int> out;
    for (double x : xs) out.push_back(com_period(x));
    return out;
  };
  const auto f = app::refine_flip(periods, b.lower, b.upper, 1e-3, 3, 10);
  CAPTURE(f.lower, f.upper, f.rounds);
  CHECK(f.upper - f.lower <= 1e-3 * f.upper);
  CHECK(calls == f.rounds);
  CHECK(f.evaluations == 3 * f.rounds);
  // Critical slowing down: at gamma = exact - delta the leading multiplier is about -(1 - 0.55 delta)
  // (derived from trace 1 + rho - gamma, det rho), so 20000 iterations settle to 1e-6 only for
  // delta > ln(1e6) / (0.55 * 20000) = 1.3e-3: the loss of period 1 is seen up to that far below.
  constexpr double slowing_bias = 1.3e-3;
  CHECK(f.upper >= exact - slowing_bias);
  CHECK(f.lower <= exact + 1e-12);
  CHECK_THAT(f.estimate(), WithinAbs(exact, slowing_bias + (f.upper - f.lower)));
}

TEST_CASE("continue in com-map's physical amplitude finds the flip at the converted gamma", "[physics]") {
  app::ContinueConfig c;
  c.system = "com-map";
  c.sets = {{"N", 20.0}};
  c.param = "a";
  c.from = 1e-5;
  c.to = 2e-4;
  c.start = c.from;
  c.ic = {std::numbers::pi / 2, 0.0};
  const auto r = app::run_continuation(c);
  REQUIRE(r.results.size() == 1);
  bool found = false;
  for (const auto& e : r.results[0].events) {
    if (e.type != analysis::EventType::flip) continue;
    found = true;
    // gamma = 2 omega^2 a (1 + e) N / g = 2 (1 + rho) at the flip: a = 3.8 g / (2 omega^2 1.9 N).
    const double w = std::numbers::pi / 0.05;
    const double a = 2 * 1.9 * 9.81 / (2 * w * w * 1.9 * 20);
    CHECK_THAT(e.parameter, WithinRel(a, 1e-8));  // locate_tolerance 1e-11 in arclength, conversion linear in a
  }
  CHECK(found);
  CHECK(app::continuation_report(c, r).find(" m ") != std::string::npos);  // the event carries its unit
}

TEST_CASE("continue: a physical parameter cannot be mixed with the map's own", "[unit]") {
  app::ContinueConfig c;
  c.system = "com-map";
  c.sets = {{"gamma", 3.0}};
  c.param = "a";
  c.from = 1e-5;
  c.to = 2e-4;
  c.start = c.from;
  CHECK_THROWS_AS(app::validate(c), InvalidArgument);
}

TEST_CASE("parse_case_range converts explicit units and refuses wrong ones", "[unit]") {
  // Tolerance 1e-15: a conversion is one multiplication by a ratio of powers of ten (6 mm x 0.1 =
  // 0.6000000000000001, 1.9e-16 relative), i.e. within a few ulp of the decimal value.
  const auto r = app::parse_case_range("amplitude=1mm:0.006m:6", "--param");
  CHECK_THAT(r.from, WithinRel(0.1, 1e-15));
  CHECK_THAT(r.to, WithinRel(0.6, 1e-15));
  CHECK(r.count == 6);
  const auto plain = app::parse_case_range("amplitude=0.1:0.6:6", "--param");
  CHECK(plain.from == 0.1);
  CHECK_THROWS_WITH(app::parse_case_range("amplitude=0.1Hz:0.6:6", "--param"), Catch::Contains("--param amplitude is a length (cm); 'Hz' is a frequency"));
  CHECK_THROWS_WITH(app::parse_case_range("restitution=0.5cm:0.9:3", "--param"), Catch::Contains("--param restitution is a pure number"));
  // The space form and the units of core's one table (the same as --set and case keys).
  CHECK_THAT(app::parse_case_range("amplitude=1.5 mm:6 mm:3", "--param").to, WithinRel(0.6, 1e-15));
  CHECK_THAT(app::parse_case_range("tap_duration=50ms:0.06:3", "--param").from, WithinRel(0.05, 1e-15));
  CHECK_THROWS_WITH(app::parse_case_range("amplitude=1parsec:2:3", "--param"), Catch::Contains("unknown unit 'parsec'"));
}

TEST_CASE("model_for_case: the published conversion, and an unknown model names the nearest", "[unit]") {
  dem::DemCase c;
  c.n_spheres = 20;
  c.amplitude = 0.15;
  const auto m = app::model_for_case("com-map", c, 0.1);
  const double gamma = std::get<maps::ComMap>(m).gamma;
  CHECK_THAT(gamma, WithinRel(maps::com_gamma(maps::TapPhysical{}), 1e-12));  // 0.15 cm = the SI default 0.0015 m
  CHECK_THROWS_WITH(app::model_for_case("taped-ball", c, 0.1), Catch::Contains("did you mean 'tapped-ball'"));
}

namespace {
app::ValidateConfig small_case() {
  app::ValidateConfig c;
  c.base.n_spheres = 1;
  c.base.floor = "periodic";
  c.base.tap_start = 0.01;
  c.base.restitution = 0.5;
  c.base.min_flight = 0.0;
  c.param = app::parse_case_range("amplitude=0.1:0.3:3", "--param");
  c.models = {"tapped-ball", "com-map"};
  c.taps = 24;
  c.transient = 8;
  c.model_transient = 200;
  c.divergence_values = 1;
  c.divergence_taps = 10;
  c.fit_values = 0;
  c.flip_rounds = 1;
  c.threads = 2;
  return c;
}
}  // namespace

TEST_CASE("the validation chain end to end on one sphere, a few amplitudes, short runs", "[physics]") {
  const app::ValidateConfig c = small_case();
  const auto r = app::run_validation(c);
  REQUIRE(r.dem.runs.size() == 3);
  for (const auto& run : r.dem.runs) {
    REQUIRE(run.status == Status::ok);
    CHECK(run.taps.size() == 24);
  }
  REQUIRE(r.models.size() == 2);
  const auto& tb = r.models[0];
  CHECK(tb.model == "tapped-ball");
  REQUIRE(tb.periods.size() == 3);
  CHECK(tb.predicted > 0);
  // One sphere is the exact tapped ball (docs/validation.md, "N = 1"): its one-step error of the apex is
  // within the per-tap deviation measured there (3.1e-2 of the launch height over 12 taps at K1 = 1e8).
  CHECK(tb.prediction_relative < 0.05);
  CHECK(r.models[1].prediction_relative > tb.prediction_relative);  // the com-map's conversion is farther off
  // The same run on one thread gives the same numbers (runs in value order, no shared state).
  app::ValidateConfig one = c;
  one.threads = 1;
  const auto r1 = app::run_validation(one);
  for (std::size_t k = 0; k < 3; ++k) CHECK(r1.dem.runs[k].taps.back().com_y_apex == r.dem.runs[k].taps.back().com_y_apex);
  CHECK(r1.models[0].prediction_rms == tb.prediction_rms);

  tapdyn::testing::TempDir d("validate_lib");
  const std::string dir = d.file("out");
  const auto files = app::write_validation(c, r, Provenance{"validate", "(test)", {}, {}}, dir, false);
  CHECK(files.size() == 4);
  for (const auto& f : files) CHECK(fs::exists(f));
  for (const auto& e : fs::directory_iterator(d.file("")))  // no staging directory left beside it
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("tapdyn validate: bad input is one line, exit 2, nothing left", "[unit]") {
  tapdyn::testing::TempDir d("validate_cli");
  const std::string out = d.file("v");
  const std::string fig5 = std::string("'") + TAPDYN_SOURCE_DIR + "/data/cases/fig5.toml'";
  for (const std::string args : {"--model taped-ball --param amplitude=0.1:0.3:3",
                                 "--model tapped-ball --param n_spheres=1:5:3",
                                 "--model tapped-ball --param amplitude=0.1s:0.3:3",
                                 "--model tapped-ball --param amplitude=0.1:0.3:3 --holdout 1.5"}) {
    CAPTURE(args);
    const auto r = tapdyn::testing::run_tapdyn("validate --case " + fig5 + " " + args + " -o '" + out + "'");
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
  const auto r = tapdyn::testing::run_tapdyn("validate --case " + fig5 + " --model taped-ball --param amplitude=0.1:0.3:3 -o '" + out + "'");
  CHECK(r.err.find("did you mean 'tapped-ball'") != std::string::npos);
  const auto n = tapdyn::testing::run_tapdyn("validate --case " + fig5 + " --model tapped-ball --param n_spheres=1:5:3 -o '" + out + "'");
  CHECK(n.err.find("not a real number") != std::string::npos);
}

TEST_CASE("tapdyn validate --help gives the units", "[unit]") {
  const auto r = tapdyn::testing::run_tapdyn("validate --help");
  CHECK(r.status == 0);
  CHECK(r.out.find("cm") != std::string::npos);
  CHECK(r.out.find("Example") != std::string::npos);
}

TEST_CASE("the full validation of the Fig. 5 column (51 amplitudes, 200 taps)", "[.slow]") {
  app::ValidateConfig c;
  c.base = dem::load_case(std::string(TAPDYN_SOURCE_DIR) + "/data/cases/fig5.toml");
  c.param = app::parse_case_range("amplitude=0.1:0.6:51", "--param");
  c.models = app::validation_models();
  const auto r = app::run_validation(c);
  for (const auto& run : r.dem.runs) CHECK(run.status == Status::ok);
  CHECK(r.dem.flip_found);
}
