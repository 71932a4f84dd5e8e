// SPDX-License-Identifier: MIT
// A BSR run: its options' check and the time loop with its observers (run).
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

void validate(const RunOptions& o) {
  if (!(o.duration >= 0.0 && std::isfinite(o.duration))) bad("RunOptions::duration", o.duration, "must be >= 0");
  if (!(o.output_interval > 0.0)) bad("RunOptions::output_interval", o.output_interval, "must be > 0");
  if (!(o.courant > 0.0 && o.courant <= max_courant))
    bad("RunOptions::courant", o.courant, "must be in (0, " + format_double(max_courant) + "]");
  if (!(o.negative_density_tolerance >= 0.0))
    bad("RunOptions::negative_density_tolerance", o.negative_density_tolerance, "must be >= 0");
  if (o.max_steps < 1) bad("RunOptions::max_steps", static_cast<double>(o.max_steps), "must be >= 1");
}

double RunResult::cell_steps_per_second() const {
  return wall_seconds > 0.0 ? static_cast<double>(cells) * static_cast<double>(steps) / wall_seconds : 0.0;
}

RunResult run(const BsrParams& p, const BsrState& s0, const RunOptions& o) {
  validate(p);
  validate(o);
  const long long n = p.n_cells();
  if (static_cast<long long>(s0.rho.size()) != n || s0.u.size() != s0.rho.size())
    throw InvalidArgument("bsr::run: state has " + std::to_string(s0.rho.size()) + " cells; params need " +
                          std::to_string(n));
  RunResult r;
  r.cells = n;
  BsrState s = s0;
  const double t_end = s0.t + o.duration;
  // Floor velocity jumps (half-sine starts and ends, a vibration's start): u_rel −= Δẏ0 there.
  std::vector<std::pair<double, double>> jumps;
  const Floor& fl = p.floor;
  if (fl.motion == FloorMotion::single_tap || fl.motion == FloorMotion::periodic) {
    const double dv = fl.amplitude * std::numbers::pi / fl.duration;
    for (long long k = 0;; ++k) {
      const double ts = tap_start(fl, k);
      if (ts < 0.0 || ts > t_end) break;
      if (ts > s0.t) jumps.emplace_back(ts, dv);
      if (ts + fl.duration > s0.t && ts + fl.duration <= t_end) jumps.emplace_back(ts + fl.duration, dv);
    }
  } else if (fl.motion == FloorMotion::vibration && fl.start > s0.t && fl.start <= t_end) {
    jumps.emplace_back(fl.start, 2.0 * std::numbers::pi * fl.frequency * fl.amplitude);
  }
  std::sort(jumps.begin(), jumps.end());
  double rho_ref = 0.0;
  for (double v : s0.rho) rho_ref = std::max(rho_ref, v);
  const double neg_limit = -o.negative_density_tolerance * rho_ref;

  auto record = [&]() {
    const double y0 = floor_position(fl, s.t), v0 = floor_velocity(fl, s.t);
    r.times.push_back(s.t);
    r.floor_y.push_back(y0);
    for (double m : s.markers) r.markers.push_back(y0 + m);
    double ke = 0.0;
    for (std::size_t i = 0; i < s.rho.size(); ++i) ke += s.rho[i] * (s.u[i] + v0) * (s.u[i] + v0);
    r.ke.push_back(0.5 * p.mass() * ke * p.cell());
    r.mass.push_back(total_mass(s, p));
    if (o.record_fields) {
      r.rho.insert(r.rho.end(), s.rho.begin(), s.rho.end());
      for (double v : s.u) r.u.push_back(v + v0);
    }
  };
  record();
  const auto start = std::chrono::steady_clock::now();
  std::size_t next_jump = 0;
  long long next_out = 1;
  const double tiny = 1e-12 * std::max(o.output_interval, 1e-300);
  r.status = Status::ok;
  Progress progress("bsr time (per mille)", 1000);
  while (s.t < t_end - tiny) {
    progress.update(std::llround(1000.0 * std::min(1.0, (s.t - s0.t) / (t_end - s0.t))));
    if (r.steps >= o.max_steps) {
      r.status = Status::not_converged;
      r.message = "step limit " + std::to_string(o.max_steps) + " reached at t = " + format_double(s.t) + " s";
      break;
    }
    const double t_out = std::min(s0.t + static_cast<double>(next_out) * o.output_interval, t_end);
    double target = t_out;
    if (next_jump < jumps.size()) target = std::min(target, jumps[next_jump].first);
    double dt = max_time_step(s, p, o.courant);
    bool hit = false;
    if (s.t + dt >= target - tiny) {
      dt = target - s.t;
      hit = true;
    } else if (s.t + 2.0 * dt > target) {
      dt = 0.5 * (target - s.t);  // two near-equal steps rather than one sliver
    }
    advance(s, p, dt);
    ++r.steps;
    if (hit) s.t = target;
    // Non-finite or negative density (beyond the tolerance) stops the run, keeping the records.
    for (std::size_t i = 0; i < s.rho.size(); ++i) {
      r.min_density = std::min(r.min_density, s.rho[i]);
      if (!std::isfinite(s.rho[i]) || !std::isfinite(s.u[i]) || s.rho[i] < neg_limit) {
        r.status = Status::non_finite;
        r.message = std::string(std::isfinite(s.rho[i]) && std::isfinite(s.u[i]) ? "negative density " : "non-finite field ") +
                    "rho = " + format_double(s.rho[i]) + " /cm at t = " + format_double(s.t) + " s, xi = " +
                    format_double(cell_centre(p, static_cast<long long>(i))) + " cm above the floor (cell " +
                    std::to_string(i) + ")";
        break;
      }
    }
    if (r.status != Status::ok) break;
    while (next_jump < jumps.size() && jumps[next_jump].first <= s.t + tiny) {
      for (double& v : s.u) v -= jumps[next_jump].second;
      ++next_jump;
    }
    if (s.t >= t_out - tiny) {
      record();
      ++next_out;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == Status::ok) r.message = "completed " + std::to_string(r.steps) + " steps";
  r.final_state = std::move(s);
  return r;
}

}  // namespace tapdyn::bsr
