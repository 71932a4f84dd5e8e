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
    // Pairwise forces and impulses: the total momentum (0 at the start) moves by round-off only
    // (measured 3e-16 / 3e-15 g cm/s against momenta ~0.03-0.1).
    CHECK(pmax <= 1e-12 * max_abs_momentum_scale(p, s) * static_cast<double>(s.x.size()));
    // Bonds open and close here (free ends), so H is conserved only to O((omega dt)^2) and bounded:
    // measured 1.3e-4 (contact), 1.5e-5 (kernel) over 2e4 steps at Courant 0.5.
    CHECK(worst <= 1e-3);
  }
}

TEST_CASE("lagrangian: confined elastic column, all contacts closed: Verlet's shadow energy to round-off",
          "[physics]") {
  // No gravity, no tap, e = 1: a column compressed between the floor mirror and a top wall (strain
  // 1e-3 plus a bump of 2e-4, so every bond stays closed and the force is linear in x). Velocity
  // Verlet then conserves H - (dt^2/8) |grad V|^2/mu exactly; the only error is round-off.
  lg::Params p = fig4(lg::Closure::contact, 8);
  p.restitution = 1.0;
  p.gravity = 0.0;
  lg::State s = compressed(p, 1e-3, 2e-4);
  p.top_wall = s.x.back() + 0.5 * (p.diameter / 8.0) * (1.0 - 1e-3);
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
  INFO("relative error of H " << wh << ", of the shadow energy " << ws);
  // The target 1e-10 over 1e5 steps, on the quantity Verlet conserves (measured 2e-14..1e-13).
  CHECK(ws <= 1e-10);
  // H itself oscillates by O((omega dt)^2) at Courant 0.5, bounded (measured ~3e-3); 1e-2 is the
  // (omega dt)^2/8 = 1/8 bound of the stiffest mode scaled by its tiny share of the energy.
  CHECK(wh <= 1e-2);
}

TEST_CASE("lagrangian: the static column on a fixed floor stays put (contact closure)", "[physics]") {
  // The initial state is the closure's exact discrete equilibrium, so any drift is round-off.
  lg::Params p = fig4(lg::Closure::contact, 4);
  lg::State s = lg::initial_state(p);
  const auto c0 = lg::sphere_centres(p, s);
  lg::RunOptions o;
  o.duration = 0.05;  // the [.slow] version runs the 1 s of the target
  o.output_interval = 0.01;
  const lg::RunResult r = lg::run(p, s, o);
  REQUIRE(r.status == tapdyn::Status::ok);
  const auto c1 = lg::sphere_centres(p, r.final_state);
  double drift = 0.0;
  for (std::size_t k = 0; k < c0.size(); ++k) drift = std::max(drift, std::abs(c1[k] - c0[k]));
  INFO("drift " << drift / p.diameter << " d");
  CHECK(drift <= 1e-9 * p.diameter);  // round-off of forces ~1e2 dyn on 2.6e-3 g over 1e5 steps; measured 0
}

TEST_CASE("lagrangian: static column over 1 s (target <= 0.01 d)", "[.slow]") {
  lg::Params p = fig4(lg::Closure::contact, 4);
  lg::State s = lg::initial_state(p);
  const auto c0 = lg::sphere_centres(p, s);
  lg::RunOptions o;
  o.duration = 1.0;
  o.output_interval = 0.1;
  const lg::RunResult r = lg::run(p, s, o);
  REQUIRE(r.status == tapdyn::Status::ok);
  const auto c1 = lg::sphere_centres(p, r.final_state);
  double drift = 0.0;
  for (std::size_t k = 0; k < c0.size(); ++k) drift = std::max(drift, std::abs(c1[k] - c0[k]));
  CHECK(drift <= 0.01 * p.diameter);
}

TEST_CASE("lagrangian: a pulse crosses the column at the contact closure's sound speed", "[physics]") {
  // e = 1, no gravity; the column precompressed by 1e-3 between the floor and a wall (contacts stay
  // closed). A velocity bump at mid-column splits into two halves moving at dM/dt = sqrt(K1/m)
  // spheres/s, i.e. c = s0 sqrt(K1/m) cm/s with s0 = d (1 - 1e-3) the lab spacing.
  const long long q = 8;
  lg::Params p = fig4(lg::Closure::contact, q);
  p.restitution = 1.0;
  p.gravity = 0.0;
  p.n_spheres = 40;
  lg::State s = compressed(p, 1e-3, 0.0);
  p.top_wall = s.x.back() + 0.5 * (p.diameter / static_cast<double>(q)) * (1.0 - 1e-3);
  const double M0 = 20.0, w = 1.5;  // bump centre and width (spheres)
  auto mass_of = [q](std::size_t i) { return (static_cast<double>(i) + 0.5) / static_cast<double>(q); };
  for (std::size_t i = 0; i < s.x.size(); ++i)
    s.p[i] = p.cell_mass() * 1.0 * std::exp(-std::pow((mass_of(i) - M0) / w, 2));  // 1 cm/s peak
  const double cm = std::sqrt(p.k1 / p.sphere_mass());  // spheres/s
  const double T = 10.0 / cm;                             // the upper half travels 10 spheres
  const double dt = T / std::ceil(T / lg::time_step(p, s, 0.5));
  for (double t = 0.0; t < T - 0.5 * dt; t += dt) lg::step(p, s, dt);
  // Centroid (in M) of the kinetic energy above M0: it moves at the group velocity.
  double e = 0.0, em = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (mass_of(i) > M0) {
      e += s.p[i] * s.p[i];
      em += s.p[i] * s.p[i] * mass_of(i);
    }
  const double speed = (em / e - M0) / T * p.diameter * (1.0 - 1e-3);
  const double c = p.diameter * (1.0 - 1e-3) * cm;
  INFO("measured " << speed << " cm/s, analytic " << c);
  // Lattice dispersion for a bump of 1.5 spheres = 12 cells: group-velocity deficit ~ (k h)^2/8 with
  // k h ~ 1/12: 1e-3; plus the energy of the lower half left above M0 at T: 2e-3 allows both.
  CHECK(std::abs(speed - c) <= 2e-3 * c);
  CHECK(std::abs(c - p.sound_speed() * (1.0 - 1e-3)) <= 1e-12 * c);  // c = d sqrt(K1/m) at m0 = 1
}

TEST_CASE("lagrangian: binary restitution of the Walton-Braun weights", "[physics]") {
  // Two spheres (q = 1: two cells), no floor, no gravity, approaching at 12.6 cm/s: weight 1 while
  // approaching, e^2 while separating, so the rebound speed is e times the approach speed.
  for (auto c : {lg::Closure::contact, lg::Closure::kernel})
    for (double e : {0.5, 0.9, 0.98}) {
      lg::Params p;
      p.closure = c;
      p.n_spheres = 2;
      p.cells_per_sphere = 1;
      p.floor = false;
      p.gravity = 0.0;
      p.restitution = e;
      p.dissipation_velocity = 0.0;  // the sign function: e exactly
      lg::State s;
      s.x = {1.0, 1.0 + p.diameter + 1e-3};
      s.p = {0.5 * 12.6 * p.cell_mass(), -0.5 * 12.6 * p.cell_mass()};
      const double dt = lg::time_step(p, s, 0.05);
      for (int k = 0; k < 400000 && s.x[1] - s.x[0] < p.diameter + 2e-3; ++k) lg::step(p, s, dt);
      const double rel = (s.p[1] - s.p[0]) / p.cell_mass();
      INFO(lg::to_string(c) << " e = " << e << ": rebound " << rel << " cm/s");
      // Splitting error O(dt) on a contact of ~(pi/omega)/dt = 60 steps: measured within 1e-3.
      CHECK(rel / 12.6 == Approx(e).epsilon(2e-3));
    }
}

TEST_CASE("lagrangian: per-tap events of a column thrown by a half-sine tap", "[physics]") {
  // a = 0.5 cm, tau = 0.05 s: the floor's velocity jumps to V = a pi/tau = 31.4 cm/s at the start, an
  // impact on the stiff column, which rebounds at once (as the DEM's does) with about (1 + e) V:
  // take-off within a few sound crossings (2 cm / 1.95e4 cm/s = 1e-4 s), then a ballistic flight.
  lg::Params p = fig4(lg::Closure::contact, 2);
  p.floor_motion.motion = tapdyn::FloorMotion::single_tap;
  p.floor_motion.amplitude = 0.5;
  p.floor_motion.duration = 0.05;
  lg::RunOptions o;
  o.duration = 0.2;
  o.output_interval = 0.01;
  const auto ev = lg::tap_events(p, lg::initial_state(p), o);
  REQUIRE(ev.size() == 1);
  const auto& e = ev[0];
  REQUIRE(e.took_off);
  REQUIRE(e.reached_apex);
  REQUIRE(e.landed);
  const double V = 0.5 * std::numbers::pi / 0.05, g = 981.0;
  INFO("take-off " << e.t_takeoff << " s, v " << e.v_takeoff << " cm/s; apex " << e.t_apex << " s; impact "
                   << e.t_impact << " s");
  CHECK(e.t_takeoff <= 5e-4);
  // (1 + e) V for a rigid body; the chain keeps a little energy in internal vibration: measured
  // 61.37 cm/s = 0.986 (1 + e) V; 3 %.
  CHECK(e.v_takeoff == Approx((1.0 + p.restitution) * V).epsilon(0.03));
  CHECK(e.t_takeoff < e.t_apex);
  CHECK(e.t_apex < e.t_impact);
  // Ballistic flight of the centre of mass (no floor force between take-off and impact): the apex
  // after v/g and the rise v^2/(2g), to the step and the linear interpolation of the apex.
  CHECK(e.t_apex - e.t_takeoff == Approx(e.v_takeoff / g).epsilon(1e-3));
  CHECK(e.y_apex - e.y_takeoff == Approx(e.v_takeoff * e.v_takeoff / (2.0 * g)).epsilon(1e-3));
}

TEST_CASE("lagrangian: the kernel closure's static column agrees with the Eulerian solver's", "[physics]") {
  // Both discretise eq. (8)'s kernel (soft: m0 = m0_hyd) and relax to its static equilibrium, a smooth
  // profile: the Eulerian mass coordinate at the Lagrangian sphere centres must be k + 1/2.
  BsrParams e;
  e.restitution = 0.98;
  e.dissipation_velocity = 1.0;
  e.height = 3.0;
  e.cells_per_radius = 5;
  e.m0 = hydrostatic_m0(e, 10);
  const RelaxResult re = relax_column(e, initial_state(e, 10), RelaxOptions{});
  REQUIRE(re.status == tapdyn::Status::ok);
  lg::Params p = fig4(lg::Closure::kernel, 8);
  p.dissipation_velocity = 1.0;
  const lg::RelaxResult rl = lg::relax(p, lg::initial_state(p));
  REQUIRE(rl.status == tapdyn::Status::ok);
  const auto c = lg::sphere_centres(p, rl.state);
  double worst = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double m = mass_coordinate(re.state, e, c[k]);
    worst = std::max(worst, std::abs(m - (static_cast<double>(k) + 0.5)));
    INFO("sphere " << k << ": centre " << c[k] << " cm, Eulerian M " << m);
  }
  INFO("max |M - (k + 1/2)| = " << worst << " spheres");
  // The two discretisations converge to each other at first order (the Eulerian free-top edge is
  // O(h), docs/bsr.md): measured 0.023 spheres at (cells per radius 5, q 8) and 0.011 at (8, 16).
  CHECK(worst <= 0.05);
}
