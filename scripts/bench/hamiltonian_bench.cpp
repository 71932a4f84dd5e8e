// SPDX-License-Identifier: MIT
// Point-vortex interaction sum: pair interactions per second of PointVortices::operator()
// against a plain hand-written double loop in the same run (1 and 2 OpenMP threads), and the
// time per step of rk4, gauss4 and the pair splitting for N = 10, 100, 1000, 10000.
// Prints a table; figures and the command in docs/performance.md ("Hamiltonian").
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "tapdyn/hamiltonian/configurations.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"

namespace {
using clk = std::chrono::steady_clock;

// The baseline: the same formula, written the obvious way, serial.
void plain_loop(const std::vector<double>& g, const double* z, double* dz) {
  const int n = static_cast<int>(g.size());
  for (int k = 0; k < n; ++k) {
    double u = 0.0, v = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      const double dx = z[2 * k] - z[2 * j], dy = z[2 * k + 1] - z[2 * j + 1];
      const double w = g[static_cast<std::size_t>(j)] / (dx * dx + dy * dy);
      u -= w * dy;
      v += w * dx;
    }
    dz[2 * k] = u;
    dz[2 * k + 1] = v;
  }
}

template <class F>
double best_seconds(F f, int reps) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = clk::now();
    f();
    best = std::min(best, std::chrono::duration<double>(clk::now() - t0).count());
  }
  return best;
}
}  // namespace

int main() {
  using namespace tapdyn::hamiltonian;
  std::printf("# N  pairs/s(plain loop)  pairs/s(tapdyn, 1 thread)  pairs/s(tapdyn, 2 threads)  ratio1  ratio2\n");
  for (int n : {10, 100, 1000, 10000}) {
    const auto c = random_vortices(n, 1);
    const PointVortices v{c.gamma, false};
    Eigen::VectorXd dz(2 * n), dz2(2 * n);
    const double pairs = static_cast<double>(n) * (n - 1);
    const int calls = std::max(1, static_cast<int>(3e7 / pairs));
    const int reps = n >= 10000 ? 3 : 5;
    const double tp = best_seconds([&] { for (int i = 0; i < calls; ++i) plain_loop(c.gamma, c.z.data(), dz.data()); }, reps);
    omp_set_num_threads(1);
    const double t1 = best_seconds([&] { for (int i = 0; i < calls; ++i) v(c.z, dz2, 0.0); }, reps);
    omp_set_num_threads(2);
    const double t2 = best_seconds([&] { for (int i = 0; i < calls; ++i) v(c.z, dz2, 0.0); }, reps);
    const double r = calls * pairs;
    std::printf("%6d  %.3e  %.3e  %.3e  %.2f  %.2f\n", n, r / tp, r / t1, r / t2, tp / t1, tp / t2);
  }
  std::printf("# N  seconds/step: rk4(2 threads)  gauss4(2 threads)  pair(serial)\n");
  for (int n : {10, 100, 1000, 10000}) {
    const auto c = random_vortices(n, 1);
    const PointVortices v{c.gamma, false};
    omp_set_num_threads(2);
    // Steps small enough that every scheme stays in its regime (gauss4 converges in a few sweeps).
    const double dt = 1e-4;
    const int steps = n >= 10000 ? 1 : (n >= 1000 ? 3 : 100);
    Eigen::VectorXd z = c.z;
    RungeKutta4 rk;
    const double trk = best_seconds([&] { for (int i = 0; i < steps; ++i) rk.do_step(v, z, 0.0, dt); }, 3) / steps;
    GaussLegendre<2> gl;
    z = c.z;
    const double tgl = n >= 10000 ? 0.0 : best_seconds([&] { for (int i = 0; i < steps; ++i) gl.do_step(v, z, 0.0, dt); }, 3) / steps;
    PairSplitting ps;
    z = c.z;
    const double tps = best_seconds([&] { for (int i = 0; i < steps; ++i) ps.do_step(v, z, 0.0, dt); }, 3) / steps;
    std::printf("%6d  %.3e  %.3e  %.3e\n", n, trk, tgl, tps);
  }
  return 0;
}
