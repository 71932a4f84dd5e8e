// SPDX-License-Identifier: MIT
#include "tapdyn/dem/sections.hpp"

#include <algorithm>
#include <cmath>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::dem {

std::string_view to_string(TapOutcome o) {
  switch (o) {
    case TapOutcome::flew: return "flew";
    case TapOutcome::stayed: return "stayed";
    case TapOutcome::in_flight: return "in_flight";
  }
  return "unknown";
}

int code(TapOutcome o) {
  switch (o) {
    case TapOutcome::flew: return 0;
    case TapOutcome::stayed: return 1;
    case TapOutcome::in_flight: return 2;
  }
  return -1;
}

void validate(const SectionOptions& o) {
  if (!(std::isfinite(o.min_flight) && o.min_flight >= 0.0))
    throw InvalidArgument("SectionOptions::min_flight = " + format_double(o.min_flight) + "; must be >= 0 (s)");
}

SectionTracker::SectionTracker(const ColumnParams& p, const ColumnState& initial, const SectionOptions& o)
    : floor_(p.floor), options_(o) {
  validate(o);
  for (long long k = 0; k < p.n_spheres(); ++k) total_mass_ += p.mass(k);
  phase_unit_ = floor_.motion == FloorMotion::periodic ? floor_.frequency : 1.0 / floor_.duration;
  t_next_ = tap_start(floor_, 0);
  contact_ = !initial.force_prev.empty() && initial.force_prev[0] > 0.0;
  prev_delta_ = initial.delta_prev.empty() ? 0.0 : initial.delta_prev[0];
  prev_v_ = initial.mass_v / total_mass_;
}

void SectionTracker::observe(const ColumnState& s) {
  // The step just taken used F_0 and δ_0 at t_i = (step − 1)Δt; mass_v is Σ m v^(i+1/2), i.e. the
  // velocity just after that force acted; prev_v_ is Σ m v^(i−1/2)/M, the velocity just before.
  const double dt = s.dt;
  const double t = static_cast<double>(s.step - 1) * dt;
  const double f0 = s.force_prev[0], d0 = s.delta_prev[0];
  const double com_y = s.mass_y / total_mass_, com_v = s.mass_v / total_mass_;
  while (t_next_ >= 0.0 && t >= t_next_) {
    TapSection sec;
    sec.tap = next_tap_;
    sec.t_start = t;
    sec.com_y_start = com_y;
    sec.com_v_start = prev_v_;  // v^(i−1/2): the state before the tap's first force
    taps_.push_back(sec);
    t_next_ = tap_start(floor_, ++next_tap_);
  }
  const bool contact = f0 > 0.0;
  const long long current = static_cast<long long>(taps_.size()) - 1;
  if (contact_ && !contact && !flight_ && current >= 0 && !taps_.back().took_off) {
    // Separation: a candidate take-off of the current tap, confirmed after min_flight.
    candidate_ = true;
    owner_ = current;
    pending_ = TapSection{};
    pending_.t_takeoff = t;
    pending_.com_y_takeoff = com_y;
    pending_.v_takeoff = com_v;
    pending_.floor_v_takeoff = floor_velocity(floor_, t);
    pending_.t_apex = t;
    pending_.com_y_apex = com_y;
  }
  if (!contact && (candidate_ || flight_)) {
    TapSection& rec = flight_ ? taps_[static_cast<std::size_t>(owner_)] : pending_;
    if (com_y > rec.com_y_apex) {
      rec.com_y_apex = com_y;
      rec.t_apex = t;
    }
    if (candidate_ && t - pending_.t_takeoff >= options_.min_flight) {
      TapSection& o = taps_[static_cast<std::size_t>(owner_)];
      o.took_off = true;
      o.t_takeoff = pending_.t_takeoff;
      o.com_y_takeoff = pending_.com_y_takeoff;
      o.v_takeoff = pending_.v_takeoff;
      o.floor_v_takeoff = pending_.floor_v_takeoff;
      o.t_apex = pending_.t_apex;
      o.com_y_apex = pending_.com_y_apex;
      candidate_ = false;
      flight_ = true;
    }
  }
  if (!contact_ && contact) {
    const double u = floor_velocity(floor_, t);
    if (flight_ && prev_v_ >= u) {
      // The lowest sphere touches the floor while the column's centre of mass still moves away from
      // it (v_com >= floor velocity): the column is loose, not landing; the flight goes on.
      ++taps_[static_cast<std::size_t>(owner_)].chatters;
    } else if (flight_) {
      TapSection& o = taps_[static_cast<std::size_t>(owner_)];
      // δ_0 crosses 0 between the steps at t − Δt and t: interpolate the contact instant.
      const double frac = prev_delta_ < d0 ? std::clamp(-prev_delta_ / (d0 - prev_delta_), 0.0, 1.0) : 1.0;
      o.impacted = true;
      o.t_impact = t - dt + frac * dt;
      o.phase_impact = (o.t_impact - o.t_start) * phase_unit_;
      o.v_impact = prev_v_;
      o.floor_y_impact = floor_position(floor_, o.t_impact);
      o.floor_v_impact = floor_velocity(floor_, o.t_impact);
      flight_ = false;
    } else if (candidate_) {
      ++taps_[static_cast<std::size_t>(owner_)].chatters;
      candidate_ = false;
    }
  }
  contact_ = contact;
  prev_delta_ = d0;
  prev_v_ = com_v;
}

void SectionTracker::finish(const ColumnState& s) {
  const double t_end = s.time();
  for (std::size_t k = 0; k < taps_.size(); ++k) {
    TapSection& o = taps_[k];
    const double window_end = k + 1 < taps_.size() ? taps_[k + 1].t_start : t_end;
    if (!o.took_off) o.outcome = TapOutcome::stayed;
    else if (o.impacted && o.t_impact < window_end) o.outcome = TapOutcome::flew;
    else o.outcome = TapOutcome::in_flight;
  }
}

}  // namespace tapdyn::dem
