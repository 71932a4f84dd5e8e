// SPDX-License-Identifier: MIT
#pragma once
/// Orbits of a map: transient, recorded points, escape detection and period detection.
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/core/concepts.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/wrap.hpp"

namespace tapdyn::analysis {

/// Options of `orbit`.
struct OrbitOptions {
  long long transient = 1000;       ///< iterations discarded before recording (>= 0)
  long long record = 100;           ///< points recorded after the transient (>= 1)
  double escape_radius = 1e8;       ///< the orbit has escaped when max|x_i| exceeds this (state units, > 0)
  int max_period = 64;              ///< largest period looked for (>= 1; 0 in results means none up to this)
  double period_tolerance = 1e-7;   ///< |x_{n+p} − x_n|∞ <= tol·(1 + |x_n|∞) over the record for period p (> 0)
};
void validate(const OrbitOptions& o);

template <class V>
void visit_fields(OrbitOptions& o, V&& v) {
  v("transient", o.transient, "iterations dropped before recording");
  v("record", o.record, "points recorded per orbit");
  v("escape_radius", o.escape_radius, "orbit escapes when max |x_i| exceeds this");
  v("max_period", o.max_period, "largest period detected (0 in output: none found)");
  v("period_tolerance", o.period_tolerance, "relative tolerance of period detection");
}

/// An orbit segment and what was learnt about it.
template <class State>
struct OrbitResult {
  Status status = Status::not_run;
  std::string message;         ///< why, when status != ok
  std::vector<State> points;   ///< recorded points (empty unless status == ok)
  State final_state;           ///< last finite state reached
  int period = 0;              ///< smallest detected period, 0 if none <= max_period
  long long iterations = 0;    ///< map evaluations performed
};

/// True while x is finite and inside the escape radius; sets status otherwise.
template <class State>
inline Status check_state(const State& x, double escape_radius) {
  const double m = x.cwiseAbs().maxCoeff();
  if (!std::isfinite(m)) return Status::non_finite;  // NaN propagates into the max as NaN
  if (m > escape_radius) return Status::escaped;
  return Status::ok;
}

/// Smallest p in [1, max_period] such that every recorded pair (x_n, x_{n+p}) agrees
/// to tol·(1 + |x_n|∞), distances taken modulo the coordinate periods; 0 if none.
template <class State>
int detect_period(const std::vector<State>& pts, const State& periods, int max_period, double tol) {
  const long long m = static_cast<long long>(pts.size());
  for (int p = 1; p <= max_period && p < m; ++p) {
    bool ok = true;
    for (long long n = 0; n + p < m && ok; ++n) {
      const double scale = 1.0 + pts[static_cast<std::size_t>(n)].cwiseAbs().maxCoeff();
      ok = wrapped_distance(pts[static_cast<std::size_t>(n + p)], pts[static_cast<std::size_t>(n)], periods) <= tol * scale;
    }
    if (ok) return p;
  }
  return 0;
}

namespace detail {
/// The failure exit of `orbit`, out of line and cold so that the iteration loops keep the
/// state in registers (building the message inline made the loop spill it; see
/// docs/performance.md).
template <class State>
[[gnu::cold, gnu::noinline]] void orbit_failed(OrbitResult<State>& r, Status s, long long n, const State& last) {
  r.status = s;
  r.message = std::string(s == Status::escaped ? "escaped" : "became non-finite") + " at iteration " +
              std::to_string(n + 1);
  r.iterations = n + 1;
  r.points.clear();
  r.final_state = last;
}
}  // namespace detail

/// Iterates `map` from `x0`: `transient` steps dropped, then `record` points kept, the
/// state checked after every step (escape or non-finite ends the orbit with that status),
/// and the period of the recorded segment detected.
template <iterated_map M>
OrbitResult<state_t<M>> orbit(const M& map, const state_t<M>& x0, const OrbitOptions& opt = {}) {
  using State = state_t<M>;
  OrbitResult<State> r;
  State x = x0;
  r.final_state = x0;
  if (Status s = check_state(x, opt.escape_radius); s != Status::ok) {
    r.status = s;
    r.message = "initial condition is not finite or outside the escape radius";
    return r;
  }
  const double radius = opt.escape_radius;
  // Transient and record in separate loops: the transient loop does nothing but iterate.
  Progress progress("iterations", opt.transient + opt.record);
  for (long long n = 0; n < opt.transient; ++n) {
    progress.advance();
    const State y = map(x);
    if (Status s = check_state(y, radius); s != Status::ok) [[unlikely]] {
      detail::orbit_failed(r, s, n, x);
      return r;
    }
    x = y;
  }
  r.points.reserve(static_cast<std::size_t>(opt.record));
  const long long total = opt.transient + opt.record;
  for (long long n = opt.transient; n < total; ++n) {
    progress.advance();
    const State y = map(x);
    if (Status s = check_state(y, radius); s != Status::ok) [[unlikely]] {
      detail::orbit_failed(r, s, n, x);
      return r;
    }
    x = y;
    r.points.push_back(x);
  }
  r.iterations = total;
  r.final_state = x;
  r.period = detect_period(r.points, periods_of(map), opt.max_period, opt.period_tolerance);
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
