// SPDX-License-Identifier: MIT
#pragma once
/// Runs of a column: the time-step rule (paper Sec. 4.1), the overlap guard, samples and per-tap records.
#include <functional>
#include <string>
#include <vector>

#include "tapdyn/core/status.hpp"
#include "tapdyn/dem/column.hpp"
#include "tapdyn/dem/sections.hpp"

namespace tapdyn::dem {

/// Options of a run. Every field has a default; `validate` checks them.
struct RunOptions {
  double duration = 1.0;              ///< simulated time (s)
  double dt = 0.0;                    ///< time step (s); 0: choose it by the time-step rule
  double steps_per_contact = 50.0;    ///< resolution: Δt = t_c,min / this (a contact spans >= 50 steps)
  double max_overlap_fraction = 0.01; ///< overlap limit as a fraction of the smaller diameter (paper: 1%)
  double trial_duration = 0.0;        ///< length of the trial run of the time-step rule (s); 0: the whole run
  int max_refinements = 4;            ///< halvings of Δt the rule may try before giving up
  double output_interval = 1e-3;      ///< time between samples (s), rounded to a whole number of steps
  bool record_samples = true;         ///< keep a Sample at each output time
  bool record_trajectories = false;   ///< keep y_k and v_k at each output time (N values each)
  bool record_taps = true;            ///< keep a TapSection per tap (take-off, apex, impact; sections.hpp)
  SectionOptions sections;            ///< event definitions of the per-tap sections
  bool progress = false;              ///< a progress line with ETA on stderr (terminals only)
};
/// Throws InvalidArgument naming the field.
void validate(const RunOptions& o);

/// What the time-step rule chose.
struct TimeStepChoice {
  Status status = Status::not_run;
  std::string message;
  double dt_paper = 0.0;       ///< the paper's loading-period estimate e √(ρπd³/(12 K1)) (s)
  double contact_time = 0.0;   ///< shortest contact duration t_c = (π/2)√(m*/K1)(1 + e) (s)
  double dt = 0.0;             ///< chosen Δt (s)
  double worst_overlap = 0.0;  ///< worst overlap in the trial run at the chosen Δt (cm)
  int refinements = 0;         ///< halvings done
};

/// Result of a run.
struct RunResult {
  Status status = Status::not_run;
  std::string message;            ///< why the status is what it is
  TimeStepChoice time_step;       ///< the rule's choice (or the given Δt, with dt_paper for reference)
  double overlap_limit = 0.0;     ///< cm
  double worst_overlap = 0.0;     ///< worst overlap of the run (cm)
  std::string worst_contact;      ///< where it was seen
  long long steps = 0;            ///< steps done
  double wall_seconds = 0.0;      ///< wall time of the main run (excluding the trial)
  double initial_energy = 0.0;    ///< E0 (erg)
  std::vector<Sample> samples;    ///< at each output time (record_samples)
  std::vector<double> trajectories; ///< rows of (t, y_1..y_N, v_1..v_N) at output times, flattened
  std::vector<TapSection> taps;   ///< per tap (record_taps)
  ColumnState final_state;        ///< the state at the end
  double particle_steps_per_second() const;
};

/// Observer called at every output time with the state and its sample.
using Observer = std::function<void(const ColumnState&, const Sample&)>;

/// The time-step rule: Δt = t_c,min / steps_per_contact (a fixed multiple of the paper's estimate),
/// then halved until the trial run's worst overlap is within the limit. Never throws on a physical
/// failure: status overlap_exceeded with a message if the limit is still broken after max_refinements.
TimeStepChoice choose_time_step(const ColumnParams& p, const std::vector<double>& y0, const std::vector<double>& v0,
                                const RunOptions& o);

/// Runs the column from synchronous positions `y0` and velocities `v0` at t = 0. Validates params and
/// options (InvalidArgument). A run whose overlap exceeds the limit stops with status overlap_exceeded
/// and a message naming the time, contact and overlap.
RunResult run(const ColumnParams& p, const std::vector<double>& y0, const std::vector<double>& v0,
              const RunOptions& o, const Observer& observer = {});

}  // namespace tapdyn::dem
