// SPDX-License-Identifier: MIT
// The mass-coordinate BSR column (lib/bsr lagrangian.hpp): the elastic Hamiltonian and its gradient,
// energy and momentum in the elastic limit, the static column, the sound speed, the binary
// restitution of the dissipative weights, agreement with the Eulerian solver.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/bsr/bsr.hpp"
#include "tapdyn/bsr/lagrangian.hpp"

using namespace tapdyn::bsr;
namespace lg = tapdyn::bsr::lagrangian;

namespace {

/// The Fig. 4 column (10 glass spheres, d = 0.2 cm, K1 = 1e8 dyn/cm, e = 0.98).
lg::Params fig4(lg::Closure c, long long q) {
  lg::Params p;
  p.restitution = 0.98;
  p.closure = c;
  p.cells_per_sphere = q;
  if (c == lg::Closure::kernel) p.m0 = lg::hydrostatic_m0(p);
  return p;
}

/// An elastic column with no gravity, compressed by a strain eps (uniformly) plus a smooth bump.
lg::State compressed(const lg::Params& p, double eps, double bump) {
  lg::State s;
  const auto n = static_cast<std::size_t>(p.n_cells());
  const double h = p.diameter / static_cast<double>(p.cells_per_sphere);
  s.x.resize(n);
  s.p.assign(n, 0.0);
  double x = 0.5 * h * (1.0 - eps);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = x;
    const double m = (static_cast<double>(i) + 1.0) / static_cast<double>(n);
    x += h * (1.0 - eps - bump * std::sin(std::numbers::pi * m) * std::sin(std::numbers::pi * m));
  }
  return s;
}

double max_abs_momentum_scale(const lg::Params& p, const lg::State& s) {
  double m = 0.0;
  for (double v : s.p) m = std::max(m, std::abs(v));
  return std::max(m, p.cell_mass() * 1.0);
}

}  // namespace

TEST_CASE("lagrangian: the Hamiltonian's gradient is its derivative (both closures, with the floor mirror)",
          "[unit]") {
  for (auto c : {lg::Closure::contact, lg::Closure::kernel}) {
    lg::Params p = fig4(c, 4);
    p.n_spheres = 3;
    lg::State s = lg::initial_state(p);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      s.x[i] -= 1e-3 * std::sin(static_cast<double>(i));  // compress some pairs
      s.p[i] = 1e-3 * static_cast<double>(i);
    }
    std::vector<double> gx, gp;
    lg::hamiltonian_gradient(p, s.x, s.p, 0.0, gx, gp);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      // Central difference with step 1e-7 cm on a piecewise-quadratic H: exact up to round-off
      // (H ~ 1e3 erg, ulp 1e-13, / 2e-7 cm ~ 1e-6 dyn) unless a contact opens inside the step.
      const double dx = 1e-7;
      auto xp = s.x, xm = s.x;
      xp[i] += dx;
      xm[i] -= dx;
      const double fd = (lg::hamiltonian(p, xp, s.p) - lg::hamiltonian(p, xm, s.p)) / (2.0 * dx);
      INFO(lg::to_string(c) << " cell " << i << ": " << gx[i] << " vs " << fd);
      CHECK(std::abs(gx[i] - fd) <= 1e-4 * std::max(1.0, std::abs(gx[i])));
      CHECK(gp[i] == Approx(s.p[i] / p.cell_mass()).epsilon(1e-15));
    }
  }
}

TEST_CASE("lagrangian: elastic, no gravity, no floor: momentum exact, energy bounded", "[physics]") {
  for (auto c : {lg::Closure::contact, lg::Closure::kernel}) {
    lg::Params p = fig4(c, 8);
    p.restitution = 1.0;
    p.gravity = 0.0;
    p.floor = false;
    if (c == lg::Closure::kernel) p.m0 = 1e5;
    lg::State s = compressed(p, 0.0, 1e-3);
    const double h = p.diameter / 8.0;
    for (auto& v : s.x) v += 1.0;
    if (c == lg::Closure::kernel) {
      // The kernel at spacing h: every pair within d interacts, so a uniform spacing is compressed.
      for (std::size_t i = 0; i < s.x.size(); ++i) s.x[i] = 1.0 + static_cast<double>(i) * h * 0.5;
    }
    const double e0 = lg::hamiltonian(p, s.x, s.p);
    const double dt = lg::time_step(p, s, 0.5);
    double worst = 0.0, pmax = 0.0;
    for (int k = 0; k < 20000; ++k) {
      lg::step(p, s, dt);
      worst = std::max(worst, std::abs(lg::hamiltonian(p, s.x, s.p) - e0) / e0);
      pmax = std::max(pmax, std::abs(lg::total_momentum(s)));
    }
    INFO(lg::to_string(c) << ": energy error " << worst << ", momentum " << pmax);
    WARN(lg::to_string(c) << ": rel energy error " << worst << " momentum " << pmax << " scale "
                          << max_abs_momentum_scale(p, s));
    CHECK(pmax <= 1e-12 * max_abs_momentum_scale(p, s) * static_cast<double>(s.x.size()));
    CHECK(worst < 1.0);
  }
}

TEST_CASE("lagrangian: confined elastic column, all contacts closed: Verlet's shadow energy to round-off",
          "[physics]") {
  lg::Params p = fig4(lg::Closure::contact, 8);
  p.restitution = 1.0;
  p.gravity = 0.0;
  p.top_wall = 2.0 * (1.0 - 1e-3);
  lg::State s = compressed(p, 1e-3, 2e-4);
  const double dt = lg::time_step(p, s, 0.5);
  const double h0 = lg::hamiltonian(p, s.x, s.p), s0 = lg::shadow_energy(p, s, dt);
  double wh = 0.0, ws = 0.0;
  for (int k = 0; k < 100000; ++k) {
    lg::step(p, s, dt);
    if (k % 100 == 0) {
      wh = std::max(wh, std::abs(lg::hamiltonian(p, s.x, s.p) - h0) / h0);
      ws = std::max(ws, std::abs(lg::shadow_energy(p, s, dt) - s0) / s0);
    }
  }
  WARN("H rel error " << wh << " shadow " << ws);
  CHECK(ws <= 1e-10);
}
