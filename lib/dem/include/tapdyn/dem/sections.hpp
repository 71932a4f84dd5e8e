// SPDX-License-Identifier: MIT
#pragma once
/// Section events of a tapped column: per tap, the take-off, apex and impact of the column on the
/// floor, found step by step from the floor contact force (definitions and their justification:
/// docs/dem.md, "Section events"). Units: cm, g, s.
#include <string_view>
#include <vector>

#include "tapdyn/dem/column.hpp"

namespace tapdyn::dem {

/// What the column did in a tap's window [t_n, t_(n+1)) (the last tap's window ends with the run).
enum class TapOutcome {
  flew,       ///< took off and came down on the floor again inside the window
  stayed,     ///< no take-off in the window: the column stayed on the floor (or was still landing)
  in_flight,  ///< took off but was still in flight at the next tap's start (or at the end of the run)
};
std::string_view to_string(TapOutcome o);
/// Numeric code written in data files: 0 flew, 1 stayed, 2 in_flight.
int code(TapOutcome o);

/// Section data of one tap. "Centre of mass" (com) is Σ m y / M and Σ m v / M of the whole column.
/// Event fields are meaningful when their flag (took_off, impacted) is set, and 0 otherwise.
struct TapSection {
  long long tap = 0;          ///< n (0-based)
  double t_start = 0.0;       ///< first step time at or after the tap's start t_n (s)
  double com_y_start = 0.0;   ///< centre of mass height at t_start (cm): the stroboscopic section
  double com_v_start = 0.0;   ///< its velocity (cm/s)
  TapOutcome outcome = TapOutcome::stayed;
  long long chatters = 0;     ///< separations shorter than min_flight, and floor contacts during a flight with the com still receding (v_com >= floor velocity)
  bool took_off = false;      ///< a flight started in the window
  double t_takeoff = 0.0;     ///< first step with zero floor force that starts a flight (s)
  double com_y_takeoff = 0.0; ///< centre of mass height there (cm)
  double v_takeoff = 0.0;     ///< centre of mass velocity just after take-off (cm/s)
  double floor_v_takeoff = 0.0;  ///< floor velocity there (cm/s)
  double t_apex = 0.0;        ///< time of the highest centre of mass of the flight (s)
  double com_y_apex = 0.0;    ///< that height (cm)
  bool impacted = false;      ///< the flight ended on the floor (possibly after the next tap's start)
  double t_impact = 0.0;      ///< first floor contact after the flight with the com approaching the floor (v_com < floor velocity) (s), interpolated
  double phase_impact = 0.0;  ///< (t_impact − t_start)/T: T the tap period (periodic), τ (single tap); > 1 if in_flight
  double v_impact = 0.0;      ///< centre of mass velocity just before the impact (cm/s, < 0)
  double floor_y_impact = 0.0;   ///< floor position at the impact (cm)
  double floor_v_impact = 0.0;   ///< floor velocity at the impact (cm/s)
};

/// Options of the event tracker.
struct SectionOptions {
  /// A separation from the floor counts as a flight only if the floor force stays zero this long (s).
  /// In a column the lowest sphere chatters on the floor while the kick travels up (separations of a
  /// few contact times, ~1e-4 s); a real flight lasts at least 2v/g (2.4 ms at v = 1.2 cm/s, a = 0.01 cm).
  /// Default 5e-4 s. 0 takes every separation as a flight (exact for one sphere).
  double min_flight = 5e-4;
};
/// Throws InvalidArgument naming the field (min_flight >= 0).
void validate(const SectionOptions& o);

/// Step-by-step observer of a column run: call observe(state) after every advance. Uses the floor
/// contact force F_0 and overlap δ_0 of the step (ColumnState::force_prev[0], delta_prev[0], at time
/// (step − 1)Δt) and the column's sums Σ m y, Σ m v (ColumnState::mass_y, mass_v); O(1) per step.
class SectionTracker {
 public:
  SectionTracker(const ColumnParams& p, const ColumnState& initial, const SectionOptions& o = {});
  void observe(const ColumnState& s);
  /// Closes the last window at the state's time and sets every tap's outcome (call once, at the end).
  void finish(const ColumnState& s);
  const std::vector<TapSection>& taps() const { return taps_; }
  std::vector<TapSection>&& take() { return std::move(taps_); }

 private:
  Floor floor_;
  SectionOptions options_;
  double total_mass_ = 0.0, phase_unit_ = 0.0;
  long long next_tap_ = 0;
  double t_next_ = -1.0;
  std::vector<TapSection> taps_;
  bool contact_ = true;       // F_0 > 0 at the previous step
  double prev_delta_ = 0.0, prev_v_ = 0.0;
  // A separation not yet confirmed as a flight, and an open (confirmed) flight.
  bool candidate_ = false, flight_ = false;
  long long owner_ = -1;      // tap that owns the candidate or flight
  TapSection pending_;        // take-off and apex of the candidate
};

}  // namespace tapdyn::dem
