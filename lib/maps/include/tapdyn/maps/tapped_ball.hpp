// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <string>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Events of one tap of TappedBallMap (the section data the DEM column's taps.dat also holds).
/// Times are from the tap's start (s); heights above the floor's rest level (cm); velocities cm/s.
struct TapBallEvents {
  bool took_off = false;     ///< the ball left the floor in [0, T) for a flight of >= min_flight
  double t_takeoff = 0.0;    ///< when (s after the tap's start)
  double v_takeoff = 0.0;    ///< velocity just after take-off (cm/s)
  double t_apex = 0.0;       ///< top of that flight (s after the tap's start)
  double y_apex = 0.0;       ///< its height (cm)
  bool impacted = false;     ///< the flight ended on the floor within two tap periods
  double t_impact = 0.0;     ///< first floor contact after the take-off (s after the tap's start; > T if later)
  double v_impact = 0.0;     ///< velocity just before it (cm/s)
  bool in_flight_at_next_tap = false;  ///< the flight was still going at t = T
  bool failed = false;       ///< the event search failed (root bracketing or an impact limit)
};

namespace detail {
/// The tap's parameters a_cm, tau_s, T_s (the floor's half sine and its period), first in
/// the catalogue order of every tapped-ball map.
template <class Self, class V>
void visit_tap_floor(Self& m, V& v) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  v(ParameterSpec{"a_cm", 0, inf, true, false, "cm", "tap amplitude a (half sine a sin(pi s/tau))"}, m.a);
  v(ParameterSpec{"tau_s", 0, inf, true, false, "s", "tap duration tau"}, m.tau);
  v(ParameterSpec{"T_s", 0, inf, true, false, "s", "tap period T (>= tau_s)"}, m.period);
}
/// One tap per period: throws InvalidArgument unless T_s >= tau_s.
inline void check_one_tap_per_period(const std::string& name, double period, double tau) {
  if (period < tau)
    throw InvalidArgument(name + " parameter T_s = " + format_double(period) + " s; must be >= tau_s = " +
                          format_double(tau) + " s (one tap per period)");
}
}  // namespace detail

/// Exact tap-to-tap map of a ball on a floor driven by half-sine taps with rest between them:
///   y_f(s) = a sin(π s/τ) for 0 <= s < τ, 0 for τ <= s < T   (s = time since the tap's start),
/// the DEM's `periodic` floor (lib/dem/floor.hpp). The state is the ball's height above the floor's
/// rest level and its velocity at a tap's start, the stroboscopic section at t = nT. Between impacts
/// the ball flies freely under g; an impact with the floor moving at u maps w to u + e (u − w). A ball
/// resting on the floor at a tap's start is launched by the floor's jump to u = aπ/τ with restitution
/// e_launch: w = (1 + e_launch) aπ/τ. A ball carried by the floor leaves it where the floor's
/// deceleration a(π/τ)² sin(πs/τ) exceeds g, and at s = τ the floor stops (velocity −aπ/τ → 0), an
/// impact. On the resting floor the bounces are summed in closed form (the geometric sequence of
/// flights 2w eᵏ/g reaches rest at s + 2w/(g(1 − e))); on the moving floor the impact is found by
/// stepping with a lower bound on the gap to a bracket, then GSL's Brent solver (as BouncingBallMap),
/// and a chatter whose rebound falls below 1e-9 of the scale velocity is taken as sticking.
/// Units: cm, s (g in cm/s²). State components outside the physical domain (h < 0) have no image.
/// A granular bed as one inelastic ball: A. Mehta and J. M. Luck, Phys. Rev. Lett. 65, 393 (1990);
/// P. Douady, S. Fauve and C. Laroche, Europhys. Lett. 8, 621 (1989); both drive the ball with a
/// sinusoidal table (BouncingBallMap). The tapped case differs: the floor rests between taps, so the
/// ball can come to rest and is then launched afresh by the next tap, which is what makes the
/// column's period-1 response robust; the launch is an impulsive jump of the floor's velocity.
/// See also: BouncingBallMap, ComMap, docs/models.md.
struct TappedBallMap {
  using State = Eigen::Vector2d;  ///< (h height above the rest level (cm), v velocity (cm/s)) at a tap's start
  double a = 0.2;          ///< tap amplitude a (cm); default: d = 0.2 cm, the paper's Fig. 2 tap
  double tau = 0.05;       ///< tap duration τ (s)
  double period = 0.1;     ///< tap period T (s), >= τ; default 10 Hz
  double e = 0.9;          ///< restitution e of every impact, in (0, 1) (the launch too: e_launch = e)
  double g = 981.0;        ///< gravitational acceleration (cm/s²)
  double min_flight = 0.0; ///< events(): flights shorter than this (s) are not take-offs (the DEM's min_flight)

  State operator()(const State& x) const;
  /// Events of the tap starting from x (take-off, apex, impact), the DEM's section definitions.
  TapBallEvents events(const State& x) const;

  /// Catalogue entry (tapdyn::SystemInfo). Physical parameters in the DEM's units (cm, s), the
  /// unit in every name, so that a value meant for the com-map's SI parameters (a in m) cannot
  /// pass as one of these silently.
  static SystemInfo describe() {
    return {.name = "tapped-ball",
            .description = "exact tap-to-tap map of a ball on a floor tapped by half sines a sin(pi s/tau), 0 <= s < tau, "
                           "at rest until the next tap at T; state at each tap's start: height h (cm) and velocity v (cm/s)",
            .source = "exact impacts as the bouncing ball; inelastic-ball picture: Mehta & Luck, PRL 65, 393 (1990); "
                      "Douady, Fauve & Laroche, Europhys. Lett. 8, 621 (1989)",
            .variables = {"h", "v"}, .parameters = parameter_infos<TappedBallMap>(), .default_ic = {0.0, 0.0},
            .ic_low = {0.0, -20.0}, .ic_high = {1.0, 20.0}};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    detail::visit_tap_floor(m, v);
    v(ParameterSpec{"e", 0, 1, true, true, "1", "restitution of every impact (launch too)"}, m.e);
    v(ParameterSpec{"g_cm_s2", 0, inf, true, false, "cm/s^2", "gravitational acceleration"}, m.g);
  }
  /// One tap per period: throws InvalidArgument unless T_s >= tau_s (called by make_map).
  void check_parameters() const { detail::check_one_tap_per_period(describe().name, period, tau); }
};

/// TappedBallMap with two restitutions: e for the impacts of a flying ball, e_launch for a ball
/// resting on (carried by) the floor when the floor's velocity jumps (the tap's start and end). The
/// DEM column shows a near-elastic launch ((1 + e) aπ/τ) and a near-inelastic landing (issue 13).
struct TappedBallTwoRestitutionMap {
  using State = Eigen::Vector2d;  ///< as TappedBallMap
  double a = 0.2;          ///< tap amplitude a (cm)
  double tau = 0.05;       ///< tap duration τ (s)
  double period = 0.1;     ///< tap period T (s), >= τ
  double e = 0.1;          ///< restitution of a flying ball's impacts, in (0, 1); default: a column's landing
  double e_launch = 0.9;   ///< restitution of the launch of a resting ball, in [0, 1]
  double g = 981.0;        ///< gravitational acceleration (cm/s²)
  double min_flight = 0.0; ///< as TappedBallMap

  State operator()(const State& x) const;
  TapBallEvents events(const State& x) const;

  /// Catalogue entry (tapdyn::SystemInfo); units as TappedBallMap.
  static SystemInfo describe() {
    return {.name = "tapped-ball-2e",
            .description = "tapped-ball with two restitutions: e for a flying ball's impacts, e_launch for the launch of a "
                           "ball resting on the floor; state h (cm), v (cm/s) at each tap's start",
            .source = "as tapped-ball; two restitutions: this toolkit (issue 13), from the DEM column's launch and landing",
            .variables = {"h", "v"}, .parameters = parameter_infos<TappedBallTwoRestitutionMap>(),
            .default_ic = {0.0, 0.0}, .ic_low = {0.0, -20.0}, .ic_high = {1.0, 20.0}};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    detail::visit_tap_floor(m, v);
    v(ParameterSpec{"e", 0, 1, true, true, "1", "restitution of a flying ball's impacts"}, m.e);
    v(ParameterSpec{"e_launch", 0, 1, false, false, "1",
                    "restitution of the launch of a ball resting on the floor (the tap's velocity jumps)"}, m.e_launch);
    v(ParameterSpec{"g_cm_s2", 0, inf, true, false, "cm/s^2", "gravitational acceleration"}, m.g);
  }
  /// One tap per period: throws InvalidArgument unless T_s >= tau_s (called by make_map).
  void check_parameters() const { detail::check_one_tap_per_period(describe().name, period, tau); }
};

}  // namespace tapdyn::maps
