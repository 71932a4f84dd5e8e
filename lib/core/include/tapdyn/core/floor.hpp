// SPDX-License-Identifier: MIT
#pragma once
/// The moving floor of a tapped column: a prescribed displacement y0(t), evaluated analytically.
#include <string>
#include <string_view>

namespace tapdyn {

/// How the floor moves.
enum class FloorMotion {
  fixed,       ///< y0 = 0
  single_tap,  ///< y0 = a sin(π(t − t0)/τ) for t0 ≤ t ≤ t0 + τ, else 0
  periodic,    ///< one half-sine tap of duration τ at t0 + n/f, n = 0, 1, …, n_taps − 1
  vibration,   ///< y0 = a sin(2πf (t − t0)) for t ≥ t0, else 0
};
std::string_view to_string(FloorMotion m);
/// Parses "fixed", "single_tap", "periodic", "vibration"; throws InvalidArgument naming `what`.
FloorMotion parse_floor_motion(std::string_view text, std::string_view what);

/// Floor kinematics (paper Sec. 4.1: y0 = a sin(πt/τ) on [0, τ]). Units: cm, s.
struct Floor {
  FloorMotion motion = FloorMotion::fixed;
  double amplitude = 0.0;   ///< a (cm); default 0
  double duration = 0.05;   ///< τ, the duration of one tap (s); paper: 0.05 s
  double start = 0.0;       ///< t0, start of the first tap or of the vibration (s); must be >= 0
  double frequency = 10.0;  ///< f (Hz) of periodic taps or of the vibration; paper: 10 Hz
  long long n_taps = 0;     ///< periodic: number of taps (0: unlimited)
};
/// Throws InvalidArgument naming the field: τ > 0, a >= 0, t0 >= 0, f > 0 and τ <= 1/f for periodic taps.
void validate(const Floor& f);

/// y0(t) (cm). Continuous in t: a half-sine starts and ends at 0.
double floor_position(const Floor& f, double t);
/// dy0/dt (cm/s). A half-sine tap jumps from 0 to aπ/τ at its start and from −aπ/τ to 0 at its
/// end; at the instants themselves the value is the right limit (aπ/τ at t0, 0 at t0 + τ).
double floor_velocity(const Floor& f, double t);
/// Start of the n-th tap (n = 0, 1, …), or a negative number if there is no such tap
/// (fixed floor, vibration, n > 0 for a single tap, n >= n_taps).
double tap_start(const Floor& f, long long n);

}  // namespace tapdyn
