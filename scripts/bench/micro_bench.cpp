// SPDX-License-Identifier: MIT
// Google Benchmark micro-benchmarks of the com-map sweep's inner pieces:
// one map step, one orbit of the benchmark case (5000 transient + 100 recorded
// iterations, with period detection), the same orbit as a hand-written loop, period
// detection alone, and one Lyapunov (tangent-map QR) step.
// Run: build/bench/scripts/bench/tapdyn_micro_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/maps/com_map.hpp"

namespace {

using tapdyn::maps::ComMap;
using State = ComMap::State;

// A value inside the benchmark grid gamma = 0:60:2000 with no period <= 64 (every orbit of the
// grid runs all its iterations: none escapes).
constexpr double bench_gamma = 45.0;

void map_step(benchmark::State& st) {
  const ComMap m{.gamma = bench_gamma};
  State x(1.0, 0.5);
  for (auto _ : st) {
    x = m(x);
    benchmark::DoNotOptimize(x);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(map_step);

void orbit_tapdyn(benchmark::State& st) {
  const ComMap m{.gamma = bench_gamma};
  const tapdyn::analysis::OrbitOptions opt{.transient = 5000, .record = 100};
  for (auto _ : st) {
    auto r = tapdyn::analysis::orbit(m, State(1.0, 0.5), opt);
    benchmark::DoNotOptimize(r.period);
  }
  st.SetItemsProcessed(st.iterations() * 5100);
}
BENCHMARK(orbit_tapdyn);

// The same orbit on two doubles, as in scripts/bench/com_map_baseline.cpp.
void orbit_by_hand(benchmark::State& st) {
  constexpr double rho = 0.9, p = 2 * std::numbers::pi;
  std::vector<double> th_rec(100), v_rec(100);
  for (auto _ : st) {
    double th = 1.0, v = 0.5;
    for (int n = 0; n < 5100; ++n) {
      double t = std::fmod(th + v, p);
      if (t < 0.0) t += p;
      if (t >= p) t = 0.0;
      const double v1 = rho * v + bench_gamma * (t <= std::numbers::pi ? std::cos(t) : 0.0);
      if (!(std::isfinite(t) && std::isfinite(v1) && std::max(std::abs(t), std::abs(v1)) <= 1e8)) break;
      th = t;
      v = v1;
      if (n >= 5000) {
        th_rec[static_cast<std::size_t>(n - 5000)] = th;
        v_rec[static_cast<std::size_t>(n - 5000)] = v;
      }
    }
    benchmark::DoNotOptimize(th_rec.data());
    benchmark::DoNotOptimize(v_rec.data());
  }
  st.SetItemsProcessed(st.iterations() * 5100);
}
BENCHMARK(orbit_by_hand);

// detect_period on the 100 recorded points of that orbit (no period found: all 64 are tried).
void period_detection(benchmark::State& st) {
  const ComMap m{.gamma = bench_gamma};
  const auto r = tapdyn::analysis::orbit(m, State(1.0, 0.5), {.transient = 5000, .record = 100});
  const State periods = m.periods();
  for (auto _ : st) {
    int p = tapdyn::analysis::detect_period(r.points, periods, 64, 1e-7);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(period_detection);

void lyapunov_step(benchmark::State& st) {
  const ComMap m{.gamma = bench_gamma};
  const tapdyn::analysis::LyapunovOptions opt{.iterations = 10000, .transient = 0, .blocks = 20};
  for (auto _ : st) {
    auto r = tapdyn::analysis::lyapunov_spectrum(m, State(1.0, 0.5), opt);
    benchmark::DoNotOptimize(r.exponents.data());
  }
  st.SetItemsProcessed(st.iterations() * 10000);
}
BENCHMARK(lyapunov_step);

}  // namespace
