// SPDX-License-Identifier: MIT
// The DEM column against the exact tapped-ball map: one sphere on periodic taps (the N = 1 identity),
// and the DEM column as a system for sweeps.
#include <cmath>
#include <filesystem>
#include <vector>

#include "support/catch.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/dem/run.hpp"
#include "tapdyn/maps/tapped_ball.hpp"
#include "tapdyn/app/dem_sweep.hpp"

using namespace tapdyn;
using Catch::Matchers::WithinAbs;

namespace {
dem::DemCase one_sphere(double a, double e, double k1, long long taps) {
  dem::DemCase c;
  c.n_spheres = 1;
  c.k1 = k1;
  c.restitution = e;
  c.floor = "periodic";
  c.amplitude = a;
  c.tap_start = 0.01;
  c.n_taps = taps;
  c.duration = c.tap_start + static_cast<double>(taps) / c.frequency;
  c.write_trajectories = c.write_com = c.write_energy = false;
  c.min_flight = 0.0;
  return c;
}

struct Deviation {
  double state = 0.0, events = 0.0;  // worst relative deviations over the taps
  double first = 0.0;                // worst relative deviation of the first tap's events
  std::vector<double> per_tap;       // worst deviation (state or events) per tap
};

/// Worst deviation of the DEM's per-tap sections from the exact map's orbit from rest, relative to
/// the launch speed (1 + e) a pi/tau (velocities) and its flight 2v/g (times) and height v^2/2g.
Deviation compare(double a, double e, double k1, long long taps) {
  const dem::DemCase c = one_sphere(a, e, k1, taps);
  const dem::DemSetup s = dem::build(c);
  const dem::RunResult r = dem::run(s.params, s.y0, s.v0, s.options);
  REQUIRE(r.status == Status::ok);
  REQUIRE(static_cast<long long>(r.taps.size()) == taps);
  const double rest = s.y0[0];
  const maps::TappedBallMap m{a, c.tap_duration, 1.0 / c.frequency, e, c.gravity, 0.0};
  const double v = (1.0 + e) * a * std::numbers::pi / c.tap_duration;
  const double ts = 2.0 * v / c.gravity, hs = v * v / (2.0 * c.gravity);
  Eigen::Vector2d x(0.0, 0.0);
  Deviation d;
  for (const auto& t : r.taps) {
    const double before = std::max(d.state, d.events);
    d.state = 0.0;
    d.events = 0.0;
    const double h = std::max(0.0, t.com_y_start - rest);
    d.state = std::max({d.state, std::abs(h - x(0)) / hs, std::abs(t.com_v_start - x(1)) / v});
    const maps::TapBallEvents ev = m.events(x);
    CAPTURE(t.tap, x.transpose(), h, t.com_v_start, ev.v_takeoff, t.v_takeoff, ev.t_impact, t.t_impact - t.t_start);
    REQUIRE(ev.took_off == t.took_off);
    if (ev.took_off) {
      d.events = std::max({d.events, std::abs(t.v_takeoff - ev.v_takeoff) / v,
                           std::abs((t.t_takeoff - t.t_start) - ev.t_takeoff) / ts});
      REQUIRE(ev.impacted == t.impacted);
      if (ev.impacted)
        d.events = std::max({d.events, std::abs((t.t_impact - t.t_start) - ev.t_impact) / ts,
                             std::abs(t.v_impact - ev.v_impact) / v});
    }
    d.per_tap.push_back(std::max(d.state, d.events));
    if (t.tap == 0) d.first = d.events;
    d.state = std::max(before, d.state);
    d.events = std::max(before, d.events);
    x = m(x);
  }
  return d;
}
}  // namespace

TEST_CASE("N = 1: the DEM's tap sections equal the exact tapped-ball map's orbit, converging as K1 grows",
          "[physics]") {
  // a = 0.3 cm, e = 0.5, 10 Hz: the ball is launched at 28.3 cm/s, lands after the tap and is still
  // bouncing at the next tap, so both the launch and the bounces on the resting floor are exercised.
  double previous_first = 1e300, previous_all = 1e300;
  for (double k1 : {1e7, 1e8, 1e9}) {
    const Deviation d = compare(0.3, 0.5, k1, 12);
    CAPTURE(k1, d.first, d.state, d.events, d.per_tap);
    const double worst = std::max(d.state, d.events);
    CHECK(d.first < previous_first);
    CHECK(worst < previous_all);
    previous_first = d.first;
    previous_all = worst;
    // The first tap's events (launch, flight, impact) carry the soft contact's O(sqrt(m/K1)) error only.
    // Issue target: 1e-3 relative at the default K1 = 1e8.
    if (k1 >= 1e8) CHECK(d.first < 1e-3);
  }
}

TEST_CASE("dem-column sweep: rows per tap, byte-identical for 1 and 2 threads and across shards", "[physics]") {
  app::DemSweepConfig c;
  c.base = one_sphere(0.3, 0.5, 1e7, 8);
  c.base.n_spheres = 3;
  c.base.min_flight = 5e-4;
  c.param = parse_param_range("amplitude=0.1:0.3:3", "--param");
  c.taps = 8;
  c.transient = 2;
  auto text = [&](int threads, Shard shard) {
    app::DemSweepConfig k = c;
    k.threads = threads;
    k.shard = shard;
    const std::string path = "column_map_test_sweep.tmp";
    AtomicFile out(path);
    const auto sum = app::run_dem_sweep(k, Provenance{"test", "test", {}, {}}, out);
    out.commit();
    const TableText t = read_table_text(path);
    std::filesystem::remove(path);
    return std::make_pair(sum, t.body);
  };
  const auto [s1, b1] = text(1, {});
  const auto [s2, b2] = text(2, {});
  REQUIRE(s1.ok == 3);
  CHECK(b1 == b2);
  const auto [sa, ba] = text(2, Shard{1, 2});
  const auto [sb, bb] = text(2, Shard{2, 2});
  // A shard's body ends in its "# shard check" line (merge verifies and drops it).
  auto rows_of = [](std::string b) {
    const auto at = b.rfind("# shard check: ");
    if (at != std::string::npos) b.erase(at);
    return b;
  };
  CHECK(bb.find("# shard check: rows = 16") != std::string::npos);  // values 2 and 3, 8 taps each
  CHECK(rows_of(ba) + rows_of(bb) == b1);
  // 3 values × 8 taps, each row the value, status, period and 18 section columns.
  std::size_t rows = 0;
  for (char ch : b1) rows += ch == '\n';
  CHECK(rows == 24);
}

TEST_CASE("dem-column sweep refuses a key that is not a real number, an unknown key, a non-periodic floor", "[unit]") {
  app::DemSweepConfig c;
  c.base = one_sphere(0.3, 0.5, 1e7, 8);
  c.taps = 8;
  c.transient = 2;
  c.param = parse_param_range("n_spheres=1:5:5", "--param");
  CHECK_THROWS_WITH(app::validate(c), Catch::Matchers::Contains("'n_spheres' is not a real number"));
  c.param = parse_param_range("amplitud=0.1:0.3:3", "--param");
  CHECK_THROWS_WITH(app::validate(c), Catch::Matchers::Contains("unknown case key 'amplitud'"));
  c.param = parse_param_range("amplitude=-0.1:0.3:3", "--param");
  CHECK_THROWS_WITH(app::validate(c), Catch::Matchers::Contains("amplitude = -0.1"));
  c.param = parse_param_range("amplitude=0.1:0.3:3", "--param");
  c.base.floor = "single_tap";
  CHECK_THROWS_WITH(app::validate(c), Catch::Matchers::Contains("floor = \"periodic\""));
}
