// SPDX-License-Identifier: MIT
#pragma once
/// Reduction of circle coordinates and distances on a cylinder or torus.
#include <cmath>

#include "tapdyn/core/concepts.hpp"

namespace tapdyn {

/// x reduced to [0, period). Exact for |x| < 2^53 · period (std::fmod is exact);
/// the final test guards the one case fmod(x) + period rounds up to period.
inline double wrap(double x, double period) {
  double r = std::fmod(x, period);
  if (r < 0.0) r += period;
  if (r >= period) r = 0.0;
  return r;
}

/// |a − b| on a circle of the given period (plain |a − b| when period == 0).
inline double circle_distance(double a, double b, double period) {
  double d = std::abs(a - b);
  if (period > 0.0) {
    d = std::fmod(d, period);
    d = std::min(d, period - d);
  }
  return d;
}

/// Max-norm distance between two states, each coordinate modulo its period.
template <class V>
double wrapped_distance(const V& a, const V& b, const V& periods) {
  double d = 0.0;
  for (int i = 0; i < a.size(); ++i) d = std::max(d, circle_distance(a(i), b(i), periods(i)));
  return d;
}

/// Coordinate periods of a map (zeros if the map has none).
template <iterated_map M>
state_t<M> periods_of(const M& m) {
  if constexpr (has_periods<M>) {
    return m.periods();
  } else {
    return state_t<M>::Zero();
  }
}

}  // namespace tapdyn
