// SPDX-License-Identifier: MIT
#include "tapdyn/dem/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/progress.hpp"

namespace tapdyn::dem {

namespace {
void require(bool ok, const char* field, double value, const char* constraint) {
  if (!ok) throw InvalidArgument(std::string("RunOptions::") + field + " = " + format_double(value) + "; " + constraint);
}

double overlap_limit(const ColumnParams& p, const RunOptions& o) {
  return o.max_overlap_fraction * *std::min_element(p.diameters.begin(), p.diameters.end());
}

long long step_count(double duration, double dt) {
  // Work bound (issue 14): duration = 1e13, dt = 1e-300 or k1 = 1e308 overflowed the cast and
  // ran "0 steps ... status ok".
  constexpr double max_steps = 1e12;
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InvalidArgument("time step dt = " + format_double(dt) +
                          " s (from the contact time of k1, density and diameter, over steps_per_contact); must be "
                          "finite and > 0");
  // Round to the nearest step when duration is a multiple of dt up to round-off.
  const double n = std::ceil(duration / dt - 1e-9);
  if (!std::isfinite(n) || n > max_steps)
    throw InvalidArgument("case key duration = " + format_double(duration) + " s needs " + format_double(n) +
                          " steps of dt = " + format_double(dt) + " s; at most 1e12 (shorten duration, or soften k1)");
  return static_cast<long long>(n);
}

std::string violation_message(const ColumnState& s, double limit, const ColumnParams& p) {
  const double d = *std::min_element(p.diameters.begin(), p.diameters.end());
  return "overlap limit exceeded at t = " + format_double(s.violation_time) + " s: " +
         contact_name(s.violation_contact) + " overlap " + format_double(s.violation_overlap) + " cm = " +
         format_double(s.violation_overlap / d) + " d > limit " + format_double(limit) + " cm (dt = " +
         format_double(s.dt) + " s)";
}
}  // namespace

void validate(const RunOptions& o) {
  require(std::isfinite(o.duration) && o.duration > 0.0, "duration", o.duration, "must be > 0");
  require(std::isfinite(o.dt) && o.dt >= 0.0, "dt", o.dt, "must be >= 0 (0: automatic)");
  require(std::isfinite(o.steps_per_contact) && o.steps_per_contact >= 1.0, "steps_per_contact", o.steps_per_contact,
          "must be >= 1");
  require(std::isfinite(o.max_overlap_fraction) && o.max_overlap_fraction > 0.0 && o.max_overlap_fraction < 0.5,
          "max_overlap_fraction", o.max_overlap_fraction, "must be in (0, 0.5)");
  require(std::isfinite(o.trial_duration) && o.trial_duration >= 0.0, "trial_duration", o.trial_duration,
          "must be >= 0 (0: the whole run)");
  require(o.max_refinements >= 0, "max_refinements", o.max_refinements, "must be >= 0");
  require(std::isfinite(o.output_interval) && o.output_interval > 0.0, "output_interval", o.output_interval,
          "must be > 0");
  validate(o.sections);
}

double RunResult::particle_steps_per_second() const {
  if (wall_seconds <= 0.0) return 0.0;
  return static_cast<double>(steps) * static_cast<double>(final_state.y.size()) / wall_seconds;
}

namespace {
// The paper's estimate and the shortest contact duration.
void time_scales(const ColumnParams& p, TimeStepChoice& c) {
  const double e = p.restitution();
  double m_min = p.mass(0), m_star = p.mass(0);  // floor contact: m* = m
  for (long long k = 0; k < p.n_spheres(); ++k) {
    m_min = std::min(m_min, p.mass(k));
    if (k > 0) m_star = std::min(m_star, p.mass(k - 1) * p.mass(k) / (p.mass(k - 1) + p.mass(k)));
  }
  c.dt_paper = e * std::sqrt(m_min / (2.0 * p.k1));  // ρπd³/12 = m/2
  c.contact_time = 0.5 * std::numbers::pi * std::sqrt(m_star / p.k1) * (1.0 + e);
}

// Worst overlap of a guarded run of `steps` steps (stops early past the limit).
double trial_overlap(const ColumnParams& p, const ColumnConstants& cc, const std::vector<double>& y0,
                     const std::vector<double>& v0, double dt, double limit, double duration, bool& exceeded) {
  ColumnState s = initial_state(p, y0, v0, dt, limit);
  const long long n = step_count(duration, dt);
  for (long long i = 0; i < n && !s.overlap_exceeded; ++i) advance(s, cc);
  exceeded = s.overlap_exceeded;
  return s.worst_overlap;
}
}  // namespace

TimeStepChoice choose_time_step(const ColumnParams& p, const std::vector<double>& y0, const std::vector<double>& v0,
                                const RunOptions& o) {
  validate(p);
  validate(o);
  TimeStepChoice c;
  time_scales(p, c);
  const ColumnConstants cc = constants(p);
  const double limit = overlap_limit(p, o);
  const double trial = o.trial_duration > 0.0 ? std::min(o.trial_duration, o.duration) : o.duration;
  double dt = c.contact_time / o.steps_per_contact;
  for (int r = 0; r <= o.max_refinements; ++r) {
    bool exceeded = false;
    c.worst_overlap = trial_overlap(p, cc, y0, v0, dt, limit, trial, exceeded);
    c.dt = dt;
    c.refinements = r;
    if (!exceeded) {
      c.status = Status::ok;
      c.message = "dt = " + format_double(dt) + " s (" + format_double(c.contact_time / dt) +
                  " steps per contact); worst overlap in the trial run " + format_double(c.worst_overlap) + " cm";
      return c;
    }
    dt *= 0.5;
  }
  c.status = Status::overlap_exceeded;
  c.message = "no time step keeps the overlap within " + format_double(limit) + " cm: worst " +
              format_double(c.worst_overlap) + " cm at dt = " + format_double(c.dt) +
              " s after " + std::to_string(o.max_refinements) + " halvings; K1 is too soft for this case";
  return c;
}

RunResult run(const ColumnParams& p, const std::vector<double>& y0, const std::vector<double>& v0, const RunOptions& o,
              const Observer& observer) {
  validate(p);
  validate(o);
  RunResult res;
  res.overlap_limit = overlap_limit(p, o);
  if (o.dt > 0.0) {
    time_scales(p, res.time_step);
    res.time_step.dt = o.dt;
    res.time_step.status = Status::ok;
    res.time_step.message = "dt = " + format_double(o.dt) + " s as given";
  } else {
    // Validate the initial state before the trial (throws on overlapping positions).
    TimeStepChoice probe;
    time_scales(p, probe);
    (void)initial_state(p, y0, v0, probe.contact_time / o.steps_per_contact, res.overlap_limit);
    res.time_step = choose_time_step(p, y0, v0, o);
    if (res.time_step.status != Status::ok) {
      res.status = res.time_step.status;
      res.message = res.time_step.message;
      return res;
    }
  }
  const double dt = res.time_step.dt;
  const ColumnConstants cc = constants(p);
  ColumnState s = initial_state(p, y0, v0, dt, res.overlap_limit);
  res.initial_energy = s.initial_energy;
  const std::size_t n = s.y.size();
  const long long n_steps = step_count(o.duration, dt);
  const long long every = std::max(1LL, std::llround(o.output_interval / dt));
  std::vector<double> v_sync(n);

  auto record = [&]() {
    if (!o.record_samples && !o.record_trajectories && !observer) return;
    const Sample smp = sample(s, cc, v_sync);
    if (o.record_samples) res.samples.push_back(smp);
    if (o.record_trajectories) {
      res.trajectories.push_back(smp.t);
      res.trajectories.insert(res.trajectories.end(), s.y.begin(), s.y.end());
      res.trajectories.insert(res.trajectories.end(), v_sync.begin(), v_sync.end());
    }
    if (observer) observer(s, smp);
  };

  // Per-tap section events, observed at every step (sections.hpp).
  std::optional<SectionTracker> sections;
  if (o.record_taps && tap_start(p.floor, 0) >= 0.0) sections.emplace(p, s, o.sections);
  Progress progress("dem", n_steps, o.progress);
  const auto start = std::chrono::steady_clock::now();
  record();
  long long since_progress = 0;
  while (s.step < n_steps) {
    advance(s, cc);
    if (s.overlap_exceeded) break;
    if (sections) sections->observe(s);
    if (s.step % every == 0 || s.step == n_steps) record();
    if (++since_progress == 65536) {
      progress.advance(since_progress);
      since_progress = 0;
    }
  }
  progress.finish();
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (sections) {
    sections->finish(s);
    res.taps = sections->take();
  }
  res.steps = s.step;
  res.worst_overlap = s.worst_overlap;
  res.worst_contact = contact_name(s.worst_contact);
  if (s.overlap_exceeded) {
    res.status = Status::overlap_exceeded;
    res.message = violation_message(s, res.overlap_limit, p);
  } else {
    res.status = Status::ok;
    res.message = "ok: " + std::to_string(s.step) + " steps of dt = " + format_double(dt) + " s";
  }
  res.final_state = std::move(s);
  return res;
}

}  // namespace tapdyn::dem
