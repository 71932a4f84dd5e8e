// SPDX-License-Identifier: MIT
#include <cmath>
#include <numbers>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/app/sweep.hpp"

using namespace tapdyn;
using namespace tapdyn::app;
using testing::TempDir;

namespace {
SweepSummary sweep_to(const SweepConfig& c, const std::string& path, const std::string& orbits = "") {
  return testing::run_to_files(path, orbits, [&](AtomicFile& out, AtomicFile* orb) {
    return run_sweep(c, Provenance{"sweep", "tapdyn sweep (test)", {}, {}}, out, orb, false);
  });
}

/// period column of each grid value (first IC), from the orbit table.
std::vector<std::pair<double, int>> periods(const std::string& orbit_file) {
  std::vector<std::pair<double, int>> out;
  for (const auto& row : read_table_rows(orbit_file)) out.emplace_back(row[0], static_cast<int>(row[row.size() - 2]));
  return out;
}
}  // namespace

TEST_CASE("logistic sweep: period 1 below r1 = 3, 2 on (3, 1+sqrt 6), 4 just above", "[physics]") {
  TempDir dir("sweep_logistic");
  SweepConfig c;
  c.system = "logistic";
  c.param = parse_param_range("r=2.5:3.54:105", "--param");  // step 0.01
  // Transient 20000: the slowest-converging grid values (2 grid steps from a flip, multiplier
  // magnitude ~0.98) contract by 0.98^20000 ~ 1e-175, far below the 1e-7 period tolerance.
  c.orbit = {.transient = 20000, .record = 64, .max_period = 16};
  sweep_to(c, dir.file("p.dat"), dir.file("o.dat"));
  int checked = 0;
  for (const auto& [r, p] : periods(dir.file("o.dat"))) {
    CAPTURE(r, p);
    // Margins of 0.015 around the flips r1 = 3 and r2 = 1 + √6, where convergence is slow.
    if (r < 3.0 - 0.015) { CHECK(p == 1); ++checked; }
    if (r > 3.0 + 0.015 && r < reference::logistic_r2 - 0.015) { CHECK(p == 2); ++checked; }
    if (r > reference::logistic_r2 + 0.005 && r < reference::logistic_r3 - 0.005) { CHECK(p == 4); ++checked; }
  }
  CHECK(checked > 90);
}

TEST_CASE("Holmes sweep detects period 1 inside the sink interval and not just above", "[physics]") {
  TempDir dir("sweep_holmes");
  const double alpha = 0.8;
  const double lo = reference::holmes_sink_lower(alpha, 1), hi = reference::holmes_sink_upper(alpha, 1);
  SweepConfig c;
  c.system = "holmes";
  c.sets = {{"alpha", alpha}};
  // Follow the orbit from its birth with a warm start, starting near the analytic fixed point.
  const double g0 = lo + 0.1;
  c.ics = {{2 * std::numbers::pi - std::acos(-2 * std::numbers::pi * (1 - alpha) / g0) + 0.01, 2 * std::numbers::pi}};
  c.warm_start = true;
  c.orbit = {.transient = 20000, .record = 64, .max_period = 16};
  c.param = ParamRange{"gamma", g0, hi - 0.05, 60, GridScale::linear};
  sweep_to(c, dir.file("in.dat"), dir.file("in.orb"));
  for (const auto& [g, p] : periods(dir.file("in.orb"))) {
    CAPTURE(g);
    CHECK(p == 1);
  }
  // Just above the flip the orbit is period 2 (it doubles), not 1.
  c.param = ParamRange{"gamma", hi + 0.02, hi + 0.1, 5, GridScale::linear};
  c.ics = {{2 * std::numbers::pi - std::acos(-2 * std::numbers::pi * (1 - alpha) / hi), 2 * std::numbers::pi}};
  sweep_to(c, dir.file("out.dat"), dir.file("out.orb"));
  for (const auto& [g, p] : periods(dir.file("out.orb"))) {
    CAPTURE(g);
    CHECK(p != 1);
    CHECK(p == 2);
  }
}

TEST_CASE("sweep output is byte-identical for 1 and 2 threads", "[physics]") {
  TempDir dir("sweep_threads");
  SweepConfig c;
  c.system = "com-map";
  c.param = parse_param_range("gamma=0:60:300", "--param");
  c.random_ics = 2;
  c.seed = 99;
  c.lyapunov = true;
  c.lyap.iterations = 2000;
  c.orbit = {.transient = 1000, .record = 20};
  c.threads = 1;
  sweep_to(c, dir.file("t1.dat"), dir.file("t1.orb"));
  c.threads = 2;
  sweep_to(c, dir.file("t2.dat"), dir.file("t2.orb"));
  CHECK(testing::slurp(dir.file("t1.dat")) == testing::slurp(dir.file("t2.dat")));
  CHECK(testing::slurp(dir.file("t1.orb")) == testing::slurp(dir.file("t2.orb")));
  // More threads than cores: threads are preempted mid-value, so values finish far out of
  // order and the writer hand-over between threads is exercised (300 values > one window).
  c.threads = 5;
  sweep_to(c, dir.file("t5.dat"), dir.file("t5.orb"));
  CHECK(testing::slurp(dir.file("t1.dat")) == testing::slurp(dir.file("t5.dat")));
  CHECK(testing::slurp(dir.file("t1.orb")) == testing::slurp(dir.file("t5.orb")));
  CHECK(read_table_rows(dir.file("t1.dat")).size() == 300 * 2 * 20);  // 2 random ICs (no default), 20 points each
}

TEST_CASE("shards merged equal the unsharded file", "[physics]") {
  TempDir dir("sweep_shards");
  SweepConfig c;
  c.system = "henon";
  c.param = parse_param_range("a=0.9:1.4:101", "--param");
  c.orbit = {.transient = 500, .record = 10};
  c.lyapunov = true;
  c.lyap.iterations = 1000;
  sweep_to(c, dir.file("whole.dat"));
  std::vector<std::string> parts;
  for (int k = 3; k >= 1; --k) {  // any order
    c.shard = Shard{k, 3};
    parts.push_back(dir.file("part" + std::to_string(k) + ".dat"));
    sweep_to(c, parts.back());
  }
  {
    AtomicFile out(dir.file("merged.dat"));
    merge_shards(parts, out);
    out.commit();
  }
  CHECK(testing::data_lines(dir.file("merged.dat")) == testing::data_lines(dir.file("whole.dat")));
  const auto a = read_table_text(dir.file("merged.dat")), b = read_table_text(dir.file("whole.dat"));
  // Same provenance except the command line, which merge rewrites (checked in merge_test).
  auto without_command = [](std::vector<std::string> h) {
    std::erase_if(h, [](const std::string& l) { return l.rfind("command: ", 0) == 0; });
    return h;
  };
  CHECK(without_command(a.header) == without_command(b.header));
  CHECK(a.columns == b.columns);
}

TEST_CASE("escaping orbits are statuses in the orbit table, never rows of numbers", "[physics]") {
  TempDir dir("sweep_escape");
  SweepConfig c;
  c.system = "henon";
  c.param = parse_param_range("a=1.0:2.0:21", "--param");  // beyond a ≈ 1.43 orbits from (0.1, 0.1) escape
  c.orbit = {.transient = 2000, .record = 10};
  const auto s = sweep_to(c, dir.file("p.dat"), dir.file("o.dat"));
  CHECK(s.escaped > 0);
  CHECK(s.ok > 0);
  CHECK(s.ok + s.escaped + s.non_finite == s.orbits);
  for (const auto& row : read_table_rows(dir.file("p.dat")))
    for (double v : row) REQUIRE(std::isfinite(v));
  long long escaped_rows = 0;
  for (const auto& row : read_table_rows(dir.file("o.dat"))) escaped_rows += row[4] == 1.0;
  CHECK(escaped_rows == s.escaped);
  CHECK(static_cast<long long>(read_table_rows(dir.file("p.dat")).size()) == 10 * s.ok);
}

TEST_CASE("sweep configuration errors name the problem", "[unit]") {
  SweepConfig c;
  c.system = "com-map";
  c.param = parse_param_range("rho=0.5:1.2:10", "--param");
  CHECK_THROWS_WITH(validate(c), Catch::Contains("rho = 1.2") && Catch::Contains("(0, 1]"));
  c.param = parse_param_range("gamma=0:10:10", "--param");
  c.sets = {{"gamma", 1.0}};
  CHECK_THROWS_WITH(validate(c), Catch::Contains("both swept"));
  c.sets = {};
  c.ics = {{1.0}};
  CHECK_THROWS_WITH(validate(c), Catch::Contains("needs 2"));
  c.ics = {};
  c.warm_start = true;
  c.shard = Shard{1, 2};
  CHECK_THROWS_WITH(validate(c), Catch::Contains("--warm-start"));
  c.warm_start = false;
  c.shard = Shard{};
  c.param = parse_param_range("zeta=0:1:10", "--param");
  CHECK_THROWS_WITH(validate(c), Catch::Contains("unknown parameter 'zeta'"));
  c.system = "nope";
  CHECK_THROWS_WITH(validate(c), Catch::Contains("unknown system 'nope'"));
}
