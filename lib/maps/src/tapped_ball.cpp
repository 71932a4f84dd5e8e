// SPDX-License-Identifier: MIT
#include "tapdyn/maps/tapped_ball.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tapdyn/core/root.hpp"

namespace tapdyn::maps {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = std::numbers::pi;

/// Parameters of both tapped-ball maps.
struct Core {
  double a, tau, period, e, e_launch, g, min_flight;
};

/// One flight: take-off (s0, y0, w0) and, if it ended, the impact (s1, w1 before the impact).
struct FlightRecord {
  double s0, y0, w0;
  bool ended = false;
  double s1 = 0.0, w1 = 0.0;
};

/// Gap between the ball in free flight from (s0, y0, w0) and the half-sine floor of the tap
/// starting at `origin`: G(s) = y0 + w0 (s − s0) − g (s − s0)²/2 − a sin(π (s − origin)/τ).
struct TapGap {
  double s0, y0, w0, g, a, k, origin;  // k = π/τ
  double gap(double s) const {
    const double d = s - s0;
    return y0 + w0 * d - 0.5 * g * d * d - a * std::sin(k * (s - origin));
  }
  double slope(double s) const { return w0 - g * (s - s0) - a * k * std::cos(k * (s - origin)); }
};

/// Brent on [lo, hi] with gap(lo) > 0 >= gap(hi) (core's GSL wrapper); NaN if it fails.
/// Absolute 1e-15 s on the time: far below the DEM's step (4e-7 s) and any physical scale.
double brent(const TapGap& fl, double lo, double hi) {
  return brent_root([&fl](double s) { return fl.gap(s); }, lo, hi, 1e-15, 4 * std::numeric_limits<double>::epsilon());
}

/// The ball over [0, s_end) from a tap's start; s_end may reach into later taps (events()).
class Simulation {
 public:
  explicit Simulation(const Core& m) : m_(m), k_(pi / m.tau), u0_(m.a * pi / m.tau) {
    scale_v_ = u0_ + m.g * m.period + 1.0;
  }

  // Floor at time s (s since the first tap's start).
  double floor_y(double s) const {
    const double sm = s - std::floor(s / m_.period) * m_.period;
    return sm < m_.tau ? m_.a * std::sin(k_ * sm) : 0.0;
  }
  double floor_v(double s) const {
    const double sm = s - std::floor(s / m_.period) * m_.period;
    return sm < m_.tau ? u0_ * std::cos(k_ * sm) : 0.0;
  }

  /// Runs from state x at s = 0 to s_end. Returns false on failure. Fills flights (every completed
  /// flight, in order, and the open one at the end) and the state at s_end.
  bool run(const Eigen::Vector2d& x, double s_end, std::vector<FlightRecord>& flights, Eigen::Vector2d& out) {
    double s = 0.0, y = x(0), w = x(1);
    if (!(std::isfinite(y) && std::isfinite(w)) || y < 0.0) return false;
    bool on_floor = y <= 0.0 && w <= 0.0;
    if (on_floor && w < 0.0) {
      // Arriving exactly at the tap's start: an impact with the floor moving at u0.
      on_floor = false;
      w = (1.0 + m_.e) * u0_ - m_.e * w;
      y = 0.0;
    }
    int impacts = 0;
    double no_contact_until = -1.0;
    while (s < s_end) {
      if (++impacts > 100000) return false;  // no physical orbit needs this many events per period
      if (on_floor) {
        const double base = std::floor(s / m_.period + 1e-12) * m_.period;
        const double sm = s - base;
        if (sm < m_.tau - 1e-12 * m_.period) {  // the tolerance stops round-off at s = base + τ re-entering the tap
          if (sm <= 1e-12 * m_.period) {
            // At rest when the tap starts: the floor's jump to u0 launches the ball.
            on_floor = false;
            y = 0.0;
            w = (1.0 + m_.e_launch) * u0_;
            continue;
          }
          // Carried by the decelerating floor: released where a k² sin(k sm) > g, else at the tap's end.
          const double q = m_.g / (m_.a * k_ * k_);
          double release = -1.0;
          if (std::sin(k_ * sm) > q) release = sm;
          else if (q < 1.0 && sm < 0.5 * m_.tau) release = std::max(sm, std::asin(q) / k_);
          if (release >= 0.0) {
            s = base + release;
            if (s >= s_end) break;
            on_floor = false;
            y = floor_y(s);
            w = floor_v(s);
            // The gap G = y_ball − y_f has G = G' = 0 here and G'' = a k² sin(k s) − g >= 0 until the
            // mirror point τ − asin(q)/k: G is convex there, so no contact can happen before it (and
            // stepping from the grazing start would crawl, G growing only at third order).
            no_contact_until = base + (q < 1.0 ? m_.tau - std::asin(q) / k_ : m_.tau);
            continue;
          }
          // The floor stops at τ from −u0: an impact of the carried ball on a resting floor.
          s = base + m_.tau;
          if (s >= s_end) break;
          on_floor = false;
          y = 0.0;
          w = m_.e_launch * u0_;
          continue;
        }
        // Resting floor: wait for the next tap.
        s = base + m_.period;
        continue;
      }
      // Flight from (s, y, w): find the next contact.
      FlightRecord fr{s, y, w};
      double s_c = nan, w_in = nan;
      double t = std::max(s, no_contact_until);
      no_contact_until = -1.0;
      bool ended = false;
      while (t < s_end) {
        const double base = std::floor(t / m_.period + 1e-12) * m_.period;
        const double sm = t - base;
        if (sm < m_.tau - 1e-12 * m_.period) {  // the tolerance stops round-off at s = base + τ re-entering the tap
          const double seg_end = base + m_.tau;
          const TapGap gp{s, y, w, m_.g, m_.a, k_, base};
          const double mm = m_.g + m_.a * k_ * k_;  // |G''| <= g + a k²
          double lo = t, glo = gp.gap(lo);
          if (glo < 0.0) glo = 0.0;  // round-off at a take-off from the floor
          bool found = false;
          const double h_min = 1e-13 * (1.0 + m_.period);
          long long steps = 0;
          while (lo < seg_end) {
            if (++steps > 10000000) return false;  // a crawl the bound cannot resolve: report, never hang
            const double sl = gp.slope(lo);
            double h = (sl + std::sqrt(std::max(0.0, sl * sl + 2.0 * mm * glo))) / mm;
            h = std::max(0.9 * h, h_min);
            const double hi = std::min(lo + h, seg_end);
            const double ghi = gp.gap(hi);
            if (ghi <= 0.0 && hi > s) {
              s_c = ghi == 0.0 ? hi : brent(gp, lo, hi);
              if (!std::isfinite(s_c)) return false;
              found = true;
              break;
            }
            lo = hi;
            glo = ghi;
          }
          if (found) {
            ended = true;
            break;
          }
          t = seg_end;
        } else {
          // Resting floor at 0 until base + T: the later root of y + w d − g d²/2 = 0.
          const double seg_end = base + m_.period;
          const double d = (w + std::sqrt(std::max(0.0, w * w + 2.0 * m_.g * y))) / m_.g;
          if (s + d < seg_end && s + d >= t) {
            s_c = s + d;
            ended = true;
            break;
          }
          t = seg_end;
        }
      }
      if (!ended || s_c >= s_end) {
        const double d = s_end - s;
        flights.push_back(fr);
        // Heights are above the floor's rest level (at a tap's start the floor is there).
        out = Eigen::Vector2d(y + w * d - 0.5 * m_.g * d * d, w - m_.g * d);
        return true;
      }
      w_in = w - m_.g * (s_c - s);
      fr.ended = true;
      fr.s1 = s_c;
      fr.w1 = w_in;
      flights.push_back(fr);
      const double u = floor_v(s_c);
      const double w_out = (1.0 + m_.e) * u - m_.e * w_in;
      s = s_c;
      y = floor_y(s_c);
      if (u == 0.0) {
        // Resting floor: the bounces 2 w eᵏ/g sum to 2 w/(g (1 − e)).
        const double base = std::floor(s / m_.period + 1e-12) * m_.period;
        const double seg_end = base + m_.period;
        const double first = 2.0 * w_out / m_.g;
        const double total = first / (1.0 - m_.e);
        if (s + first < std::min(seg_end, s_end)) {
          FlightRecord b{s, 0.0, w_out, true, s + first, -w_out};
          flights.push_back(b);  // the first bounce, for events(); the rest are shorter
          if (s + total <= seg_end) {
            s += total;
            on_floor = true;
            y = 0.0;
            w = 0.0;
            if (s >= s_end) break;
            continue;
          }
          // The k-th flight (k >= 1) starts at s + first (1 − eᵏ)/(1 − e) with w eᵏ; take the last
          // one starting before the segment's end.
          const double r = 1.0 - (seg_end - s) * (1.0 - m_.e) / first;
          double kk = std::floor(std::log(r) / std::log(m_.e));
          kk = std::max(1.0, kk);
          double sk = s + first * (1.0 - std::pow(m_.e, kk)) / (1.0 - m_.e);
          while (sk > seg_end && kk > 1.0) {
            kk -= 1.0;
            sk = s + first * (1.0 - std::pow(m_.e, kk)) / (1.0 - m_.e);
          }
          s = sk;
          w = w_out * std::pow(m_.e, kk);
          y = 0.0;
          continue;
        }
        w = w_out;
        continue;
      }
      if (w_out - u < 1e-9 * scale_v_) {
        on_floor = true;  // chatter on the moving floor has converged: the ball is carried
        w = u;
        continue;
      }
      w = w_out;
    }
    // On the floor at s_end (a tap's start: the floor is at rest at 0).
    out = Eigen::Vector2d(0.0, 0.0);
    return true;
  }

 private:
  const Core& m_;
  double k_, u0_, scale_v_;
};

bool valid(const Core& m) {
  return m.a > 0.0 && m.tau > 0.0 && m.period >= m.tau && m.e > 0.0 && m.e < 1.0 && m.e_launch >= 0.0 &&
         m.e_launch <= 1.0 && m.g > 0.0 && m.min_flight >= 0.0;
}

Eigen::Vector2d image(const Core& c, const Eigen::Vector2d& x) {
  if (!valid(c)) return Eigen::Vector2d::Constant(nan);
  Simulation sim(c);
  std::vector<FlightRecord> flights;
  Eigen::Vector2d out;
  if (!sim.run(x, c.period, flights, out)) return Eigen::Vector2d::Constant(nan);
  return out;
}

TapBallEvents tap_events(const Core& c, const Eigen::Vector2d& x) {
  TapBallEvents ev;
  if (!valid(c)) {
    ev.failed = true;
    return ev;
  }
  Simulation sim(c);
  std::vector<FlightRecord> flights;
  Eigen::Vector2d out;
  if (!sim.run(x, 2.0 * c.period, flights, out)) {
    ev.failed = true;
    return ev;
  }
  const bool resting = x(0) <= 0.0 && x(1) <= 0.0;
  for (const auto& f : flights) {
    if (f.s0 >= c.period) break;
    // A flight that began before the tap (the ball in the air at t = 0) is not this tap's take-off.
    if (f.s0 <= 0.0 && !resting) continue;
    if (f.ended && f.s1 - f.s0 < c.min_flight) continue;
    ev.took_off = true;
    ev.t_takeoff = f.s0;
    ev.v_takeoff = f.w0;
    const double top = f.s0 + std::max(0.0, f.w0) / c.g;
    const double end = f.ended ? f.s1 : 2.0 * c.period;
    const double ta = std::min(top, end);
    ev.t_apex = ta;
    ev.y_apex = f.y0 + f.w0 * (ta - f.s0) - 0.5 * c.g * (ta - f.s0) * (ta - f.s0);
    ev.impacted = f.ended;
    ev.t_impact = f.ended ? f.s1 : 0.0;
    ev.v_impact = f.ended ? f.w1 : 0.0;
    ev.in_flight_at_next_tap = !f.ended || f.s1 >= c.period;
    break;
  }
  return ev;
}

Core core(const TappedBallMap& m) { return {m.a, m.tau, m.period, m.e, m.e, m.g, m.min_flight}; }
Core core(const TappedBallTwoRestitutionMap& m) { return {m.a, m.tau, m.period, m.e, m.e_launch, m.g, m.min_flight}; }

}  // namespace

TappedBallMap::State TappedBallMap::operator()(const State& x) const { return image(core(*this), x); }
TapBallEvents TappedBallMap::events(const State& x) const { return tap_events(core(*this), x); }
TappedBallTwoRestitutionMap::State TappedBallTwoRestitutionMap::operator()(const State& x) const {
  return image(core(*this), x);
}
TapBallEvents TappedBallTwoRestitutionMap::events(const State& x) const { return tap_events(core(*this), x); }

}  // namespace tapdyn::maps
