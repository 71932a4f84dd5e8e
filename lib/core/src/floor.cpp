// SPDX-License-Identifier: MIT
#include "tapdyn/core/floor.hpp"

#include <cmath>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"


namespace tapdyn {

std::string_view to_string(FloorMotion m) {
  switch (m) {
    case FloorMotion::fixed: return "fixed";
    case FloorMotion::single_tap: return "single_tap";
    case FloorMotion::periodic: return "periodic";
    case FloorMotion::vibration: return "vibration";
  }
  return "unknown";
}

FloorMotion parse_floor_motion(std::string_view text, std::string_view what) {
  for (FloorMotion m : {FloorMotion::fixed, FloorMotion::single_tap, FloorMotion::periodic, FloorMotion::vibration})
    if (text == to_string(m)) return m;
  throw InvalidArgument(std::string(what) + " = '" + std::string(text) +
                        "'; must be one of fixed, single_tap, periodic, vibration");
}

namespace {
void require(bool ok, const char* field, double value, const char* constraint) {
  if (!ok) throw InvalidArgument(std::string("Floor::") + field + " = " + format_double(value) + "; " + constraint);
}
}  // namespace

void validate(const Floor& f) {
  require(std::isfinite(f.amplitude) && f.amplitude >= 0.0, "amplitude", f.amplitude, "must be >= 0");
  require(std::isfinite(f.duration) && f.duration > 0.0, "duration", f.duration, "must be > 0 (tap duration tau)");
  require(std::isfinite(f.start) && f.start >= 0.0, "start", f.start, "a tap must not start before t = 0");
  if (f.motion == FloorMotion::periodic || f.motion == FloorMotion::vibration)
    require(std::isfinite(f.frequency) && f.frequency > 0.0, "frequency", f.frequency, "must be > 0");
  if (f.motion == FloorMotion::periodic)
    require(f.duration * f.frequency <= 1.0, "duration", f.duration, "must be <= 1/frequency for periodic taps");
  if (f.n_taps < 0) throw InvalidArgument("Floor::n_taps = " + std::to_string(f.n_taps) + "; must be >= 0");
}

namespace {
// Time since the start of the tap in progress at t, or a negative number if none is.
double tap_phase_time(const Floor& f, double t) {
  if (t < f.start) return -1.0;
  double s = t - f.start;
  if (f.motion == FloorMotion::periodic) {
    const double period = 1.0 / f.frequency;
    const double n = std::floor(s / period);
    if (f.n_taps > 0 && n >= static_cast<double>(f.n_taps)) return -1.0;
    s -= n * period;
  }
  return s < f.duration ? s : -1.0;  // at s = τ the tap is over: y0 = 0 and velocity 0 (right limit)
}
}  // namespace

double floor_position(const Floor& f, double t) {
  switch (f.motion) {
    case FloorMotion::fixed: return 0.0;
    case FloorMotion::vibration:
      return t < f.start ? 0.0 : f.amplitude * std::sin(2.0 * std::numbers::pi * f.frequency * (t - f.start));
    case FloorMotion::single_tap:
    case FloorMotion::periodic: {
      const double s = tap_phase_time(f, t);
      return s < 0.0 ? 0.0 : f.amplitude * std::sin(std::numbers::pi * s / f.duration);
    }
  }
  return 0.0;
}

double floor_velocity(const Floor& f, double t) {
  switch (f.motion) {
    case FloorMotion::fixed: return 0.0;
    case FloorMotion::vibration: {
      const double w = 2.0 * std::numbers::pi * f.frequency;
      return t < f.start ? 0.0 : f.amplitude * w * std::cos(w * (t - f.start));
    }
    case FloorMotion::single_tap:
    case FloorMotion::periodic: {
      const double s = tap_phase_time(f, t);
      const double w = std::numbers::pi / f.duration;
      return s < 0.0 ? 0.0 : f.amplitude * w * std::cos(w * s);
    }
  }
  return 0.0;
}

double tap_start(const Floor& f, long long n) {
  if (n < 0) return -1.0;
  if (f.motion == FloorMotion::single_tap) return n == 0 ? f.start : -1.0;
  if (f.motion == FloorMotion::periodic) {
    if (f.n_taps > 0 && n >= f.n_taps) return -1.0;
    return f.start + static_cast<double>(n) / f.frequency;
  }
  return -1.0;
}

}  // namespace tapdyn
