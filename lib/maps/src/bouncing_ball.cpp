// SPDX-License-Identifier: MIT
#include "tapdyn/maps/bouncing_ball.hpp"

#include <cmath>
#include <limits>

#include "tapdyn/core/root.hpp"
#include "tapdyn/core/wrap.hpp"

namespace tapdyn::maps {

namespace {

struct Flight {
  double gamma, phi, v, sin_phi;
  /// Gap between ball and table Δ after take-off: f(Δ) = Γ sin φ + VΔ − Δ²/2 − Γ sin(φ + Δ).
  double gap(double d) const { return gamma * sin_phi + v * d - 0.5 * d * d - gamma * std::sin(phi + d); }
  /// f'(Δ): relative velocity of ball and table.
  double rel_velocity(double d) const { return v - d - gamma * std::cos(phi + d); }
};

/// Brent on [lo, hi] with gap(lo) > 0 >= gap(hi); returns the root. Relative tolerance 4ε on
/// Δ: the root is then exact to round-off of the gap function.
double brent(const Flight& fl, double lo, double hi) {
  return brent_root([&fl](double d) { return fl.gap(d); }, lo, hi, 0.0, 4 * std::numeric_limits<double>::epsilon());
}

}  // namespace

double BouncingBallMap::flight_time(double phi, double v) const {
  const Flight fl{big_gamma, phi, v, std::sin(phi)};
  const double w0 = fl.rel_velocity(0.0);
  // Scale of the problem: velocities and gaps are O(Γ + |V|).
  const double scale = big_gamma + std::abs(v) + 1.0;
  if (!(w0 > 1e-12 * scale)) return std::numeric_limits<double>::quiet_NaN();
  // |f''| = |Γ sin(φ+Δ) − 1| <= M, so f(a + h) >= f(a) + f'(a) h − M h²/2. While that
  // bound is positive the gap cannot close: stepping by (a fraction of) its first
  // positive root never skips an impact, however tangential.
  const double m = big_gamma + 1.0;
  // The ball is below the table's lowest point −Γ at Δ_max, so an impact lies in (0, Δ_max].
  const double d_max = v + std::sqrt(v * v + 2.0 * big_gamma * (1.0 + fl.sin_phi)) + 1e-9 * scale;
  double a = 0.0, fa = 0.0, wa = w0;
  const double h_min = 1e-11 * (1.0 + d_max);
  for (int step = 0; step < 1000000; ++step) {
    double h = (wa + std::sqrt(std::max(0.0, wa * wa + 2.0 * m * fa))) / m;
    h = std::max(0.9 * h, h_min);
    double b = std::min(a + h, d_max);
    const double fb = fl.gap(b);
    if (fb <= 0.0) {
      if (fb == 0.0) return b;
      return brent(fl, a, b);
    }
    if (b >= d_max) return std::numeric_limits<double>::quiet_NaN();  // unreachable in exact arithmetic
    a = b;
    fa = fb;
    wa = fl.rel_velocity(a);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

BouncingBallMap::State BouncingBallMap::operator()(const State& x) const {
  const double d = flight_time(x(0), x(1));
  if (!std::isfinite(d)) return State::Constant(std::numeric_limits<double>::quiet_NaN());
  const double phi1 = x(0) + d;
  const double v1 = (1.0 + e) * big_gamma * std::cos(phi1) - e * (x(1) - d);
  return State(wrap(phi1, 2 * std::numbers::pi), v1);
}

Eigen::Matrix2d BouncingBallMap::jacobian(const State& x) const {
  const double phi = x(0), v = x(1);
  const double d = flight_time(phi, v);
  if (!std::isfinite(d)) return Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double phi1 = phi + d;
  // Implicit differentiation of f(Δ; φ, V) = 0:
  //   f_φ = Γ (cos φ − cos(φ + Δ)),  f_V = Δ,  f_Δ = V − Δ − Γ cos(φ + Δ) (< 0 at impact).
  const double f_phi = big_gamma * (std::cos(phi) - std::cos(phi1));
  const double f_v = d;
  const double f_d = v - d - big_gamma * std::cos(phi1);
  const double d_phi = -f_phi / f_d, d_v = -f_v / f_d;
  const double s1 = (1.0 + e) * big_gamma * std::sin(phi1);
  Eigen::Matrix2d j;
  j << 1.0 + d_phi, d_v,
       -s1 * (1.0 + d_phi) + e * d_phi, -s1 * d_v - e + e * d_v;
  return j;
}

}  // namespace tapdyn::maps
