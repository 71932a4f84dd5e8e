// SPDX-License-Identifier: MIT
#include "tapdyn/bsr/lagrangian.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "checks.hpp"
#include "lagrangian_closures.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr::lagrangian {
using tapdyn::bsr::detail::bad;
namespace {

double floor_y(const Params& p, double t) { return p.floor ? floor_position(p.floor_motion, t) : 0.0; }
double floor_v(const Params& p, double t) { return p.floor ? floor_velocity(p.floor_motion, t) : 0.0; }

/// Conservative force (closure with weight D̄, gravity) at (x, t); returns the potential with gravity.
double forces(const Params& p, const std::vector<double>& x, double t, std::vector<double>& f, double& floor_force,
              detail::Scratch& sc) {
  const double mg = p.cell_mass() * p.gravity;
  f.assign(x.size(), -mg);
  double v = detail::closure_forces(p, x, floor_y(p, t), p.mean_weight(), f, floor_force, sc);
  for (double xi : x) v += mg * xi;
  return v;
}

/// The stepper with its cached force (the force at the end of a step is the next step's first).
struct Stepper {
  const Params& p;
  detail::Scratch sc;
  std::vector<double> f;
  double floor_force = 0.0, potential = 0.0;
  bool fresh = false;
  explicit Stepper(const Params& pp) : p(pp) {}
  void refresh(const State& s) {
    potential = forces(p, s.x, s.t, f, floor_force, sc);
    fresh = true;
  }
  void half_dissipation(State& s, double h, bool reverse) {
    if (p.drag > 0.0) {
      const double k = std::exp(-p.drag * h);
      for (double& q : s.p) q *= k;
    }
    detail::dissipate(p, s.x, s.p, floor_y(p, s.t), floor_v(p, s.t), h, reverse, sc);
  }
  void advance(State& s, double dt) {
    if (!fresh) refresh(s);
    const double inv = 1.0 / p.cell_mass();
    half_dissipation(s, 0.5 * dt, false);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      s.p[i] += 0.5 * dt * f[i];
      s.x[i] += dt * s.p[i] * inv;
    }
    s.t += dt;
    if (p.floor && p.closure == Closure::kernel) {
      // The kernel's mirror force vanishes at the floor (σ(0) = 0) and attracts beyond it, so a cell
      // driven through the floor would be lost; it is reflected instead (the Eulerian solver's
      // zero-flux floor; energy-neutral on a fixed floor).
      const double y0 = floor_y(p, s.t), v0 = floor_v(p, s.t);
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (s.x[i] < y0) {
          s.x[i] = 2.0 * y0 - s.x[i];
          s.p[i] = 2.0 * p.cell_mass() * v0 - s.p[i];
        }
    }
    refresh(s);
    for (std::size_t i = 0; i < s.x.size(); ++i) s.p[i] += 0.5 * dt * f[i];
    half_dissipation(s, 0.5 * dt, true);
  }
};

}  // namespace

std::string to_string(Closure c) { return c == Closure::kernel ? "kernel" : "contact"; }
Closure parse_closure(const std::string& text, const std::string& what) {
  if (text == "kernel") return Closure::kernel;
  if (text == "contact") return Closure::contact;
  throw InvalidArgument(what + " = '" + text + "'; must be kernel or contact");
}

double Params::sphere_mass() const { return density * std::numbers::pi * diameter * diameter * diameter / 6.0; }
double Params::cell_mass() const { return sphere_mass() / static_cast<double>(cells_per_sphere); }
long long Params::n_cells() const { return n_spheres * cells_per_sphere; }
double Params::sound_speed() const {
  if (closure == Closure::contact) return diameter * std::sqrt(stiffness() / sphere_mass());
  const double rho = 2.0 / diameter;
  return std::sqrt(stiffness() * mean_weight() * rho * diameter * diameter * diameter / (3.0 * sphere_mass()));
}

void validate(const Params& p) {
  if (p.n_spheres < 1) bad("n_spheres", static_cast<double>(p.n_spheres), "must be >= 1");
  if (!(p.diameter > 0.0 && std::isfinite(p.diameter))) bad("diameter", p.diameter, "must be > 0 (cm)");
  if (!(p.density > 0.0 && std::isfinite(p.density))) bad("density", p.density, "must be > 0 (g/cm^3)");
  if (!(p.k1 > 0.0 && std::isfinite(p.k1))) bad("k1", p.k1, "must be > 0 (dyn/cm)");
  if (!(p.restitution > 0.0 && p.restitution <= 1.0)) bad("restitution", p.restitution, "must be in (0, 1]");
  if (!(p.gravity >= 0.0 && std::isfinite(p.gravity))) bad("gravity", p.gravity, "must be >= 0 (cm/s^2)");
  if (!(p.m0 > 0.0 && std::isfinite(p.m0))) bad("m0", p.m0, "must be > 0");
  if (!(p.dissipation_velocity >= 0.0 && std::isfinite(p.dissipation_velocity)))
    bad("dissipation_velocity", p.dissipation_velocity, "must be >= 0 (cm/s)");
  if (p.cells_per_sphere < 1 || p.cells_per_sphere > 1000)
    bad("cells_per_sphere", static_cast<double>(p.cells_per_sphere), "must be an integer in [1, 1000]");
  if (!(p.top_wall >= 0.0 && std::isfinite(p.top_wall))) bad("top_wall", p.top_wall, "must be >= 0 (cm; 0: none)");
  if (!(p.drag >= 0.0 && std::isfinite(p.drag))) bad("drag", p.drag, "must be >= 0 (1/s)");
  tapdyn::validate(p.floor_motion);
}

void validate(const RunOptions& o) {
  if (!(o.duration >= 0.0 && std::isfinite(o.duration))) bad("duration", o.duration, "must be >= 0 (s)");
  if (!(o.output_interval > 0.0 && std::isfinite(o.output_interval)))
    bad("output_interval", o.output_interval, "must be > 0 (s)");
  if (!(o.courant > 0.0 && o.courant <= 1.0)) bad("courant", o.courant, "must be in (0, 1]");
  if (!(o.min_flight >= 0.0 && std::isfinite(o.min_flight))) bad("min_flight", o.min_flight, "must be >= 0 (s)");
  if (o.max_steps < 1) bad("max_steps", static_cast<double>(o.max_steps), "must be >= 1");
}

double hydrostatic_m0(const Params& p) {
  if (!(p.gravity > 0.0)) bad("gravity", p.gravity, "must be > 0 for a hydrostatic column");
  return 2.0 * p.k1 * p.mean_weight() * p.diameter / (3.0 * p.sphere_mass() * p.gravity * static_cast<double>(p.n_spheres));
}

double potential(const Params& p, const std::vector<double>& x, double t, std::vector<double>* force, double* floor_force) {
  detail::Scratch sc;
  std::vector<double> f;
  double ff = 0.0;
  const double v = forces(p, x, t, f, ff, sc);
  if (force) *force = std::move(f);
  if (floor_force) *floor_force = ff;
  return v;
}

double hamiltonian(const Params& p, const std::vector<double>& x, const std::vector<double>& mom, double t) {
  double k = 0.0;
  for (double q : mom) k += q * q;
  return 0.5 * k / p.cell_mass() + potential(p, x, t);
}

void hamiltonian_gradient(const Params& p, const std::vector<double>& x, const std::vector<double>& mom, double t,
                          std::vector<double>& dh_dx, std::vector<double>& dh_dp) {
  potential(p, x, t, &dh_dx);
  for (double& v : dh_dx) v = -v;
  dh_dp.resize(mom.size());
  for (std::size_t i = 0; i < mom.size(); ++i) dh_dp[i] = mom[i] / p.cell_mass();
}

double shadow_energy(const Params& p, const State& s, double dt) {
  std::vector<double> f;
  potential(p, s.x, s.t, &f);
  double g2 = 0.0;
  for (double v : f) g2 += v * v;
  return hamiltonian(p, s.x, s.p, s.t) - dt * dt / 8.0 * g2 / p.cell_mass();
}

double total_momentum(const State& s) {
  double m = 0.0;
  for (double q : s.p) m += q;
  return m;
}
double com_height(const State& s) {
  double y = 0.0;
  for (double v : s.x) y += v;
  return s.x.empty() ? 0.0 : y / static_cast<double>(s.x.size());
}
double com_velocity(const Params& p, const State& s) {
  return s.x.empty() ? 0.0 : total_momentum(s) / (p.cell_mass() * static_cast<double>(s.x.size()));
}

State initial_state(const Params& p) {
  validate(p);
  State s;
  const auto n = static_cast<std::size_t>(p.n_cells());
  const double q = static_cast<double>(p.cells_per_sphere), d = p.diameter;
  s.x.resize(n);
  s.p.assign(n, 0.0);
  const double y0 = floor_y(p, 0.0);
  if (p.closure == Closure::contact) {
    // Exact discrete equilibrium: bond i carries the weight of cells i+1.. (K1/m0) D̄ δ_i = (n−1−i) (m/q) g;
    // the floor half-bond carries all n cells.
    const double k = p.stiffness() * p.mean_weight(), wg = p.cell_mass() * (p.floor ? p.gravity : 0.0);
    s.x[0] = y0 + (d - static_cast<double>(n) * wg / k) / (2.0 * q);
    for (std::size_t i = 0; i + 1 < n; ++i) s.x[i + 1] = s.x[i] + (d - static_cast<double>(n - 1 - i) * wg / k) / q;
  } else if (p.floor && p.gravity > 0.0) {
    // Cells at the mass coordinates of ρ0 = (2/d)(1 − ξ/H), H = N d: M(ξ) = N (1 − (1 − ξ/H)²).
    const double H = static_cast<double>(p.n_spheres) * d, N = static_cast<double>(p.n_spheres);
    for (std::size_t i = 0; i < n; ++i) {
      const double M = (static_cast<double>(i) + 0.5) / q;
      s.x[i] = y0 + H * (1.0 - std::sqrt(1.0 - M / N));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) s.x[i] = y0 + (static_cast<double>(i) + 0.5) * d / q;
  }
  return s;
}

std::vector<double> sphere_centres(const Params& p, const State& s) {
  std::vector<double> x = s.x;
  if (p.closure == Closure::kernel) std::sort(x.begin(), x.end());
  const auto q = p.cells_per_sphere;
  std::vector<double> c(static_cast<std::size_t>(p.n_spheres));
  for (long long k = 0; k < p.n_spheres; ++k) {
    // Sphere k at M = k + ½: cell index q(k + ½) − ½ (an integer for odd q, halfway for even q).
    const long long twice = 2 * q * k + q - 1;  // twice the index
    const auto lo = static_cast<std::size_t>(twice / 2);
    c[static_cast<std::size_t>(k)] = twice % 2 == 0 ? x[lo] : 0.5 * (x[lo] + x[lo + 1]);
  }
  return c;
}

double time_step(const Params& p, const State& s, double courant) {
  detail::Scratch sc;
  const double w2 = detail::stiffness_bound(p, s.x, floor_y(p, s.t), sc);
  const double dt = w2 > 0.0 ? 2.0 * courant / std::sqrt(w2) : 1e-4;
  return std::min(dt, 1e-4);
}

void step(const Params& p, State& s, double dt) {
  if (!(dt > 0.0 && std::isfinite(dt))) bad("step: dt", dt, "must be > 0 (s)");
  Stepper st(p);
  st.advance(s, dt);
}

RunResult run(const Params& p, const State& s0, const RunOptions& o) {
  validate(p);
  validate(o);
  if (static_cast<long long>(s0.x.size()) != p.n_cells() || s0.p.size() != s0.x.size())
    throw InvalidArgument("lagrangian::run: state has " + std::to_string(s0.x.size()) + " cells; params need " +
                          std::to_string(p.n_cells()));
  RunResult r;
  r.cells = p.n_cells();
  State s = s0;
  Stepper st(p);
  st.refresh(s);
  auto record = [&]() {
    r.times.push_back(s.t);
    r.floor_y.push_back(floor_y(p, s.t));
    const auto c = sphere_centres(p, s);
    r.centres.insert(r.centres.end(), c.begin(), c.end());
    double k = 0.0;
    for (double q : s.p) k += q * q;
    k *= 0.5 / p.cell_mass();
    r.ke.push_back(k);
    r.energy.push_back(k + st.potential);
    r.floor_force.push_back(st.floor_force);
  };
  record();
  // Tap events (the DEM's definitions, dem::SectionTracker on branch column-map): a separation from
  // the floor is a flight only if the floor force stays 0 for min_flight (shorter ones are chatter);
  // the apex is the highest centre of mass of the flight; the impact the first floor contact after
  // it, which may come after the next tap's start (the flight stays with the tap it started in).
  const bool taps = p.floor && (p.floor_motion.motion == FloorMotion::single_tap ||
                                p.floor_motion.motion == FloorMotion::periodic);
  long long next_tap = 0;
  bool contact = true, candidate = false, flight = false;
  std::size_t owner = 0;
  TapEvents pending;
  double prev_t = s.t;
  auto events = [&]() {
    if (!taps) return;
    const double ts = tap_start(p.floor_motion, next_tap);
    if (ts >= 0.0 && ts <= s.t && ts > prev_t - 1e-15) {
      TapEvents e;
      e.tap = next_tap++;
      e.t_start = ts;
      r.events.push_back(e);
      if (candidate && !flight) candidate = false;  // an unconfirmed separation does not carry over
    }
    prev_t = s.t;
    if (r.events.empty()) return;
    const bool now = st.floor_force > 0.0;
    if (!now && !candidate && !flight && contact && !r.events.back().took_off) {  // a candidate take-off (one flight per tap)
      candidate = true;
      owner = r.events.size() - 1;
      pending = TapEvents{};
      pending.t_takeoff = s.t;
      pending.y_takeoff = com_height(s);
      pending.v_takeoff = com_velocity(p, s);
      pending.t_apex = s.t;
      pending.y_apex = pending.y_takeoff;
    }
    if (candidate || flight) {
      if (!now) {
        const double y = com_height(s);
        if (y > pending.y_apex) {
          pending.y_apex = y;
          pending.t_apex = s.t;
        }
        if (candidate && s.t - pending.t_takeoff >= o.min_flight) {  // confirmed: a flight
          flight = true;
          candidate = false;
          TapEvents& e = r.events[owner];
          e.took_off = true;
          e.t_takeoff = pending.t_takeoff;
          e.y_takeoff = pending.y_takeoff;
          e.v_takeoff = pending.v_takeoff;
        }
      } else if (candidate) {  // contact again too soon: chatter
        candidate = false;
        ++r.events[owner].chatters;
      } else {  // the flight's impact
        flight = false;
        TapEvents& e = r.events[owner];
        e.reached_apex = true;
        e.t_apex = pending.t_apex;
        e.y_apex = pending.y_apex;
        e.landed = true;
        e.t_impact = s.t;
        e.y_impact = com_height(s);
        e.v_impact = com_velocity(p, s);
      }
    }
    contact = now;
  };
  events();
  const auto start = std::chrono::steady_clock::now();
  const double t_end = s0.t + o.duration;
  r.status = Status::ok;
  for (long long k = 1; s.t < t_end - 1e-12 * o.output_interval; ++k) {
    const double t_out = std::min(s0.t + static_cast<double>(k) * o.output_interval, t_end);
    const double len = t_out - s.t;
    const double rule = time_step(p, s, o.courant);
    const auto n = static_cast<long long>(std::ceil(len / rule - 1e-9));
    const double dt = len / static_cast<double>(std::max<long long>(n, 1));
    for (long long j = 0; j < std::max<long long>(n, 1); ++j) {
      if (r.steps >= o.max_steps) {
        r.status = Status::not_converged;
        r.message = "step limit " + std::to_string(o.max_steps) + " reached at t = " + format_double(s.t) + " s";
        break;
      }
      st.advance(s, dt);
      ++r.steps;
      events();
    }
    s.t = t_out;
    if (r.status != Status::ok) break;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool crossed = p.closure == Closure::contact && i + 1 < s.x.size() && !(s.x[i + 1] > s.x[i]);
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.p[i]) || crossed) {
        r.status = Status::non_finite;
        r.message = std::string(crossed ? "cells crossed (density <= 0)" : "non-finite state") + " at t = " +
                    format_double(s.t) + " s, cell " + std::to_string(i);
        break;
      }
    }
    if (r.status != Status::ok) break;
    record();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == Status::ok) r.message = "completed " + std::to_string(r.steps) + " steps";
  r.final_state = std::move(s);
  return r;
}

std::vector<TapEvents> tap_events(const Params& p, const State& s0, const RunOptions& o) { return run(p, s0, o).events; }

RelaxResult relax(const Params& p0, const State& s0, double duration, double drag, double tolerance) {
  Params p = p0;
  p.floor_motion = Floor{};
  validate(p);
  if (!(duration > 0.0 && std::isfinite(duration))) bad("relax: duration", duration, "must be > 0 (s)");
  if (!(drag >= 0.0 && std::isfinite(drag))) bad("relax: drag", drag, "must be >= 0 (1/s)");
  if (drag == 0.0) {
    const double H = static_cast<double>(p.n_spheres) * p.diameter;
    drag = std::numbers::pi * std::sqrt(std::max(p.gravity, 1.0) * H) / H;  // 2 ω1, as the Eulerian relax_column
  }
  p.drag = drag;
  RelaxResult r;
  State s = s0;
  s.t = 0.0;
  std::fill(s.p.begin(), s.p.end(), 0.0);
  Stepper st(p);
  std::vector<double> snap;
  bool snapped = false;
  while (s.t < duration) {
    const double dt = std::min(time_step(p, s, 0.5), duration - s.t + 1e-300);
    st.advance(s, dt);
    ++r.steps;
    if (!snapped && s.t >= duration - 0.05) {
      snap = sphere_centres(p, s);
      snapped = true;
    }
  }
  const auto c = sphere_centres(p, s);
  for (std::size_t k = 0; k < c.size(); ++k)
    r.change = std::max(r.change, std::abs(c[k] - (snapped ? snap[k] : c[k])) / p.diameter);
  bool finite = true;
  for (double v : s.x) finite = finite && std::isfinite(v);
  r.status = !finite ? Status::non_finite : (r.change <= tolerance ? Status::ok : Status::not_converged);
  s.t = s0.t;
  std::fill(s.p.begin(), s.p.end(), 0.0);
  const double dy = floor_y(p0, s0.t) - 0.0;  // start on the run's floor (at rest at y0(t0))
  for (double& v : s.x) v += dy;
  r.state = std::move(s);
  return r;
}

}  // namespace tapdyn::bsr::lagrangian
