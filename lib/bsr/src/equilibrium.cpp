// SPDX-License-Identifier: MIT
// The BSR column at rest: hydrostatic m0 and relaxation to equilibrium (relax_column).
#include "tapdyn/bsr/bsr.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "checks.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr {
using detail::bad;

double hydrostatic_m0(const BsrParams& p, long long n_spheres) {
  if (!(p.gravity > 0.0)) bad("BsrParams::gravity", p.gravity, "must be > 0 for a hydrostatic column");
  if (n_spheres < 1) bad("n_spheres", static_cast<double>(n_spheres), "must be >= 1");
  const double dbar = 0.5 * (1.0 + p.restitution * p.restitution);
  return 2.0 * p.k1 * dbar * p.diameter / (3.0 * p.mass() * p.gravity * static_cast<double>(n_spheres));
}

RelaxResult relax_column(const BsrParams& p0, const BsrState& start, const RelaxOptions& o) {
  BsrParams p = p0;
  p.floor = Floor{};  // fixed floor
  p.source_u = nullptr;
  p.source_rho = nullptr;
  validate(p);
  if (!(o.duration > 0.0 && std::isfinite(o.duration))) bad("RelaxOptions::duration", o.duration, "must be > 0");
  if (!(o.drag >= 0.0 && std::isfinite(o.drag))) bad("RelaxOptions::drag", o.drag, "must be >= 0");
  if (!(o.courant > 0.0 && o.courant <= max_courant)) bad("RelaxOptions::courant", o.courant, "must be in (0, 1]");
  if (!(o.check_interval > 0.0 && std::isfinite(o.check_interval)))
    bad("RelaxOptions::check_interval", o.check_interval, "must be > 0");
  if (!(o.tolerance >= 0.0)) bad("RelaxOptions::tolerance", o.tolerance, "must be >= 0");
  if (static_cast<long long>(start.rho.size()) != p.n_cells())
    throw InvalidArgument("relax_column: state has " + std::to_string(start.rho.size()) + " cells; params need " +
                          std::to_string(p.n_cells()));
  if (o.drag > 0.0) {
    p.drag = o.drag;
  } else {
    // c(0)² = g H for the hydrostatic column; fundamental ω1 ≈ π c/(2H), critically damped at γ = 2ω1.
    double top = 0.0;
    for (std::size_t i = 0; i < start.rho.size(); ++i)
      if (start.rho[i] > 0.0) top = cell_centre(p, static_cast<long long>(i));
    const double H = std::max(top, p.diameter);
    p.drag = 2.0 * std::numbers::pi * std::sqrt(p.gravity * H) / (2.0 * H);
  }
  BsrState s = start;
  s.t = 0.0;
  std::fill(s.u.begin(), s.u.end(), 0.0);
  RelaxResult r;
  r.drag = p.drag;
  // The column's velocity: cells with ρ >= edge_fraction × max ρ (the thin edge layer above them
  // carries a negligible mass and a numerical precursor flux; docs/bsr.md).
  auto umax = [&s, &p]() {
    double v = 0.0, rmax = 0.0;
    for (double x : s.rho) rmax = std::max(rmax, x);
    for (std::size_t i = 0; i < s.u.size(); ++i)
      if (s.rho[i] >= p.edge_fraction * rmax) v = std::max(v, std::abs(s.u[i]));
    return v;
  };
  // Profile change over the last check interval: a snapshot on the first step at or after
  // duration − check_interval (the start if the run is shorter), compared with the end state.
  std::vector<double> snapshot = s.rho;
  double snapshot_t = 0.0;
  bool snapped = !(o.duration > o.check_interval);
  Progress progress("bsr relaxation time (per mille)", 1000);
  while (s.t < o.duration) {
    advance(s, p, std::min(max_time_step(s, p, o.courant), o.duration - s.t + 1e-300));
    ++r.steps;
    progress.update(std::llround(1000.0 * std::min(1.0, s.t / o.duration)));
    if (!snapped && s.t >= o.duration - o.check_interval) {
      snapshot = s.rho;
      snapshot_t = s.t;
      snapped = true;
    }
    for (std::size_t i = 0; i < s.rho.size(); ++i)
      if (!std::isfinite(s.rho[i]) || !std::isfinite(s.u[i])) {
        r.status = Status::non_finite;
        r.time = s.t;
        r.residual_velocity = umax();
        r.state = s;
        return r;
      }
  }
  {
    double dm = 0.0, rm = 0.0;
    for (std::size_t i = 0; i < s.rho.size(); ++i) {
      dm = std::max(dm, std::abs(s.rho[i] - snapshot[i]));
      rm = std::max(rm, s.rho[i]);
    }
    r.profile_change = rm > 0.0 ? dm / rm : 0.0;
    r.profile_interval = s.t - snapshot_t;
  }
  r.status = r.profile_change <= o.tolerance ? Status::ok : Status::not_converged;
  r.time = s.t;
  r.residual_velocity = umax();
  for (std::size_t i = 0; i < s.rho.size(); ++i) r.kinetic_energy += 0.5 * p.mass() * s.rho[i] * s.u[i] * s.u[i] * p.cell();
  s.t = 0.0;
  s.u.assign(s.u.size(), -floor_velocity(p0.floor, 0.0));
  s.markers = start.markers;
  r.state = std::move(s);
  return r;
}

}  // namespace tapdyn::bsr
