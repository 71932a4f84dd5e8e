// SPDX-License-Identifier: MIT
// The flow catalogue, the plane parser and the type-erased section runs.
#include <cmath>

#include "support/catalogue_conformance.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/flows/catalogue.hpp"

using namespace tapdyn;
using namespace tapdyn::flows;

TEST_CASE("flow catalogue: names, defaults, overrides, intervals", "[unit]") {
  REQUIRE(flow_catalogue().size() == builtin_flow_count);  // the run-time alternatives follow the built-ins
  testing::check_catalogue(flow_catalogue(), SystemKind::flow, [](const std::string& name) { return make_flow(name); });
  const Assignment rho{"rho", 20.0};
  const AnyFlow l = make_flow("lorenz", std::span(&rho, 1));
  CHECK(std::get<Lorenz>(l).rho == 20.0);
  CHECK_THROWS_WITH(make_flow("nosuch"), Catch::Contains("unknown flow 'nosuch'"));
  const Assignment bad{"sigma", -1.0};
  CHECK_THROWS_WITH(make_flow("lorenz", std::span(&bad, 1)), Catch::Contains("sigma = -1"));
  const Assignment unknown{"zeta", 1.0};
  CHECK_THROWS_WITH(make_flow("rossler", std::span(&unknown, 1)), Catch::Contains("unknown parameter 'zeta'"));
  CHECK(is_flow("henon-heiles"));
  CHECK_FALSE(is_flow("henon"));
  // The Henon-Heiles default IC lies on E = 1/8 (exact up to round-off).
  const auto& hh = find_flow("henon-heiles").default_ic;
  CHECK(std::abs(HenonHeiles::energy(HenonHeiles::State(hh[0], hh[1], hh[2], hh[3])) - 0.125) < 1e-15);
  // div f: Lorenz -(sigma + 1 + beta) exactly (trace of the analytic Jacobian).
  CHECK(divergence(make_flow("lorenz"), Eigen::Vector3d(1, 2, 3), 0.0) == -(10.0 + 1.0 + 8.0 / 3.0));
  CHECK(forcing_period(make_flow("duffing")) == 2.0 * std::numbers::pi / 1.2);
  CHECK_THROWS_AS(forcing_period(make_flow("lorenz")), InvalidArgument);
}

TEST_CASE("plane parser: exact normal and offset", "[unit]") {
  const std::vector<std::string> v{"x", "y", "z"};
  struct Case {
    const char* text;
    double n0, n1, n2, c;
  };
  // Every coefficient is a small binary-exact number, so the comparisons are exact.
  const Case cases[] = {
      {"z=27", 0, 0, 1, 27},         {"x+y=0", 1, 1, 0, 0},          {"2*x-y=1", 2, -1, 0, 1},
      {" x = 0.5*y + 1 ", 1, -0.5, 0, 1}, {"-z=-3", 0, 0, -1, -3},   {"3 = x", -1, 0, 0, -3},
      {"x + 2 = y - 1", 1, -1, 0, -3}, {"2x + z = 4", 2, 0, 1, 4},    {"x+x=1", 2, 0, 0, 1},
      {"1.5e1*y=0.25", 0, 15, 0, 0.25}};
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const Plane p = parse_plane(c.text, v);
    CHECK(p.normal(0) == c.n0);
    CHECK(p.normal(1) == c.n1);
    CHECK(p.normal(2) == c.n2);
    CHECK(p.offset == c.c);
  }
  const std::vector<std::string> hh{"x", "y", "px", "py"};
  const Plane q = parse_plane("px=0", hh);
  CHECK(q.normal == Eigen::Vector4d(0, 0, 1, 0));
}

TEST_CASE("plane parser: bad input names what is wrong", "[unit]") {
  const std::vector<std::string> v{"x", "y", "z"};
  struct Case {
    const char* text;
    const char* says;
  };
  const Case cases[] = {{"0*x=1", "normal"},      {"x-x=2", "normal"},   {"w=1", "unknown variable 'w'"},
                        {"z", "no '='"},          {"x=1=2", "more than one"}, {"=1", "empty left side"},
                        {"x=", "empty right side"}, {"x y=1", "joined by + or -"}, {"x+=1", "missing term"},
                        {"2*=1", "variable name must follow"}, {"x=1/2", "unexpected '/'"}, {"3=4", "normal"}};
  for (const auto& c : cases) {
    CAPTURE(c.text);
    CHECK_THROWS_WITH(parse_plane(c.text, v), Catch::Contains(c.says) && Catch::Contains("linear equation"));
  }
}

namespace {
/// The section z = 27 of the Lorenz flow (defaults), `crossings` wanted.
SectionRequest lorenz_z27(long long crossings) {
  SectionRequest r;
  r.plane = parse_plane("z=27", find_flow("lorenz").variables);
  r.crossings = crossings;
  return r;
}
}  // namespace

TEST_CASE("section run: Lorenz z = 27 crossings on the plane, in time order, upward", "[unit]") {
  SectionRequest r = lorenz_z27(50);
  r.transient = 5;
  const auto run = run_section(make_flow("lorenz"), Eigen::Vector3d(1, 1, 1), r);
  REQUIRE(run.status == Status::ok);
  REQUIRE(run.points.size() == 50);
  CHECK(run.found == 55);
  double t_prev = 0.0;
  for (const auto& c : run.points) {
    // Brent on the dense output to 1e-12 of the step: |g| at round-off (docs/poincare.md).
    CHECK(std::abs(c.state(2) - 27.0) <= 1e-10);
    CHECK(c.direction == 1);
    CHECK(c.time > t_prev);
    t_prev = c.time;
  }
}

TEST_CASE("section run: time limit keeps the crossings found and says so", "[unit]") {
  SectionRequest r = lorenz_z27(1000);
  r.time_limit = 20.0;
  const auto run = run_section(make_flow("lorenz"), Eigen::Vector3d(1, 1, 1), r);
  CHECK(run.status == Status::not_converged);
  CHECK(run.points.size() > 5);  // the mean return time on z = 27 is below 1 time unit
  CHECK(run.points.size() < 1000);
  CHECK(run.points.back().time <= 20.0);
  CHECK_THAT(run.message, Catch::Contains("found " + std::to_string(run.points.size()) + " of 1000"));
  r.plane = parse_plane("z=1000", find_flow("lorenz").variables);
  const auto never = run_section(make_flow("lorenz"), Eigen::Vector3d(1, 1, 1), r);
  CHECK(never.status == Status::not_converged);
  CHECK(never.points.empty());
}

TEST_CASE("stroboscopic section: times t_phi + kT and the StroboscopicMap's images", "[unit]") {
  const AnyFlow f = make_flow("duffing");
  SectionRequest r;
  r.strobe_phase = std::numbers::pi / 2.0;  // t_phi = T/4
  r.crossings = 5;
  const Eigen::Vector2d x0(1.0, 0.0);
  const auto run = run_section(f, x0, r);
  REQUIRE(run.status == Status::ok);
  REQUIRE(run.points.size() == 5);
  const double period = 2.0 * std::numbers::pi / 1.2;
  // Same integrator and tolerances as the StroboscopicMap: after the first sample, each
  // image must agree to a few integrator tolerances (both restart an adaptive integration
  // at t_phi + kT; the map restarts at t_phi, equivalent because f is T-periodic).
  const StroboscopicMap<Duffing> strobe(Duffing{}, std::numbers::pi / 2.0);
  for (std::size_t k = 0; k < run.points.size(); ++k) {
    CHECK(std::abs(run.points[k].time - (period / 4.0 + static_cast<double>(k) * period)) <= 1e-12 * period * 5);
    if (k > 0) {
      const Eigen::Vector2d prev = run.points[k - 1].state;
      CHECK((strobe(prev) - run.points[k].state).norm() <= 1e-7);
    }
  }
  SectionRequest bad = r;
  const AnyFlow l = make_flow("lorenz");
  CHECK_THROWS_WITH(validate(bad, l), Catch::Contains("forced"));
}

TEST_CASE("section request validation", "[unit]") {
  const AnyFlow f = make_flow("lorenz");
  SectionRequest r;
  CHECK_THROWS_WITH(validate(r, f), Catch::Contains("exactly one"));
  r.plane = parse_plane("z=27", find_flow("lorenz").variables);
  r.crossings = 0;
  CHECK_THROWS_WITH(validate(r, f), Catch::Contains("--crossings = 0"));
  r.crossings = 10;
  r.transient = -1;
  CHECK_THROWS_WITH(validate(r, f), Catch::Contains("--transient = -1"));
  r.transient = 0;
  r.time_limit = 0.0;
  CHECK_THROWS_WITH(validate(r, f), Catch::Contains("--time"));
}
