// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn validate`: the DEM column against its reduced maps over one case key (the tap amplitude).
/// The chain: a DEM sweep (dem_sweep.hpp, parallel over values), the models' orbit diagrams over the
/// same values in the same observable (the centre of mass's apex above rest per tap, cm), the first period
/// doubling located in the DEM (period detection on the sweep, refined by extra DEM runs) and in each
/// model (continuation of the fixed point, or bisection on the model's period where continuation
/// cannot follow the non-smooth map), the one-step prediction error on held-back taps, and each
/// model's λ1 against a finite-time divergence estimate from pairs of nearby DEM runs.
/// Method and definitions: docs/validation.md ("tapdyn validate").
#include <functional>
#include <string>
#include <vector>

#include "tapdyn/analysis/sequence_period.hpp"
#include "tapdyn/app/dem_sweep.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app {

/// The model families `validate` knows, in report order.
const std::vector<std::string>& validation_models();

/// The catalogue map of model `model` for the physical case `c` (units of the case: cm, g, s):
///  * com-map: the published conversion (ComMap::from_physical) with e, a = amplitude/100 m,
///    omega = pi/tap_duration, T = 1/frequency, N = n_spheres, g = gravity/100 m/s^2, so
///    gamma = 2 omega^2 a (1 + e) N / g (Blackmore, Rosato, Tricoche, Urban & Zou, Physica D 273-274, 14 (2014));
///  * holmes: alpha = e, gamma = 2 omega^2 a (1 + e)/g with omega = 2 pi frequency, the high-bounce map of a
///    table vibrating with the taps' period (P. J. Holmes, J. Sound Vib. 84, 173 (1982));
///  * tapped-ball: a_cm = amplitude, tau_s, T_s = 1/frequency, e, g_cm_s2 (exact, no conversion);
///  * tapped-ball-2e: as tapped-ball with e_launch = e of the case and the flying ball's e = `landing_e`.
/// Throws InvalidArgument for an unknown model, naming the nearest known one.
maps::AnyMap model_for_case(const std::string& model, const dem::DemCase& c, double landing_e);

/// The compared observable, the apex of the tap's flight above the rest height (cm), for model state x:
/// tapped maps: the apex of the flight above the floor's rest level (0 without a take-off); the DEM:
/// com_y_apex − the com height at rest (tap 0's start); com-map and holmes: the flight
/// of the phase velocity v (v = 2 omega V / g*, V the launch velocity), H = v^2 g* / (8 omega^2),
/// g* = g/N (com-map) or g (holmes), converted to cm; 0 for v <= 0.
double model_rise(const maps::AnyMap& model, const dem::DemCase& c, const Eigen::VectorXd& x);

/// A flip (period 1 -> period 2) bracket on a grid: `found` if some value with period 2 follows a
/// value with period 1; lower = the last period-1 value before the first such period-2 value,
/// upper = the next grid value whose run did not fail (whatever its period: near a flip the transient
/// outlasts the run, so the values just past it often have no detected period). A period of -1 marks a
/// failed run (e.g. overlap_exceeded): it is neither side of a flip.
struct FlipBracket {
  bool found = false;
  double lower = 0.0, upper = 0.0;
};
FlipBracket first_flip_bracket(const std::vector<double>& values, const std::vector<int>& periods);

/// Refines a bracket [lower, upper] of the loss of period 1 (period(lower) == 1, period(upper) != 1):
/// each round evaluates `points` equally spaced interior values (in one call of `periods`, so the
/// caller can run them in parallel) and keeps the sub-interval between the last period-1 value and
/// the next one (a value whose run failed, period -1, is skipped), until (upper − lower) <= rel_tol ·
/// upper or `max_rounds` rounds. Independent of
/// how many threads `periods` uses. Returns the final bracket; `evaluations` counts the values run.
struct FlipRefinement {
  double lower = 0.0, upper = 0.0;
  int rounds = 0, evaluations = 0;
  double estimate() const { return 0.5 * (lower + upper); }
};
FlipRefinement refine_flip(const std::function<std::vector<int>(const std::vector<double>&)>& periods, double lower,
                           double upper, double rel_tol, int points, int max_rounds);

/// Parses "KEY=FROM:TO:COUNT" for a DEM case key. FROM and TO are in the case's units (cm, s, Hz, ...)
/// or carry an explicit unit ("1mm", "1.5 mm", "50ms") converted to the key's documented unit by
/// core's units table (core/units.hpp, the same as --set and case keys). An unknown unit, a unit of
/// another dimension ("amplitude=2Hz:...") or a unit on a pure-number key throws InvalidArgument.
ParamRange parse_case_range(const std::string& text, const std::string& what);

struct ValidateConfig {
  dem::DemCase base;                       ///< the case (file and --set); floor periodic
  ParamRange param;                        ///< swept case key (the amplitude, cm) and grid
  std::vector<std::string> models;         ///< model families (validation_models())
  long long taps = 200;                    ///< DEM taps per value
  long long transient = 50;                ///< DEM taps left out of period detection, plots and errors
  long long trial_taps = 10;               ///< the time-step rule's trial run covers tap_start + this many taps (0: the whole run)
  long long model_transient = 2000;        ///< model iterations before its orbit is recorded (maps are cheap)
  /// Period detection on the DEM's section vectors (scaled by d, aπ/τ, 1; |Δx_i| <= tolerance·(1 + |x_i|)).
  /// Tolerance 0.05, measured (docs/validation.md): on the 20-sphere Fig. 5 column (26 amplitudes
  /// 0.1–0.6 cm, 120 taps, 40 transient) the period-1 runs (a <= 0.30 cm) repeat only to 0.002–0.036
  /// (the impact velocity's chatter is the noisiest component, 0.036 at a = 0.2 cm) and the clean
  /// period-2 runs (0.48–0.54 cm) to 0.009–0.033, while the first runs past the loss of period 1
  /// (0.32, 0.34 cm) deviate by 0.12–0.18: 0.05 lies in that gap. The old 1e-3 found no period anywhere.
  analysis::SequencePeriodOptions period{.max_period = 8, .tolerance = 0.05, .repeats = 3};
  double model_period_tolerance = 1e-6;    ///< period tolerance on the models' (noise-free) sequences: |Δx_i| <= this · (1 + |x_i|)
  double flip_tolerance = 0.005;           ///< flips are refined until the bracket is <= this × its upper end
  int flip_points = 3;                     ///< DEM runs per refinement round (run in parallel)
  int flip_rounds = 6;                     ///< largest number of refinement rounds
  double holdout = 0.25;                   ///< fraction of each run's taps after the transient held back for the one-step error
  int divergence_values = 5;               ///< grid values (evenly spread) with a perturbed twin DEM run
  double divergence_shift = 1e-3;          ///< twin run: initial velocity of every sphere + this (cm/s)
  long long divergence_taps = 60;          ///< taps compared in a twin pair (from the first)
  int fit_values = 9;                      ///< grid values (evenly spread) fitted for the "(fitted)" rows (app/fit.hpp); 0: no fits
  double landing_e = 0.1;                  ///< tapped-ball-2e: restitution of a flying ball's impacts without a fit
  int threads = 0;                         ///< OpenMP threads (0: the runtime's default)
};
/// Throws InvalidArgument naming the flag or key (an unknown model with the nearest name, a swept key
/// that is not a real number, a non-periodic floor, taps/transient/holdout out of range, ...).
void validate(const ValidateConfig& c);

/// One model family's results.
struct ModelValidation {
  std::string model;
  std::string parameters;                 ///< the map's parameters at the case's own value, and their source
  std::vector<int> periods;               ///< per grid value (after model_transient)
  std::vector<std::vector<double>> rises; ///< per grid value: the recorded rises (cm), taps − transient of them
  FlipBracket bracket;                    ///< on the grid
  bool flip_found = false;
  double flip = 0.0;                      ///< located first flip (units of the swept key)
  bool failed = false;                    ///< no model to run (the fit did not converge anywhere): only `parameters` is meaningful
  bool outside = false;                   ///< found on a wider grid (FROM/100 to 3 TO): outside the DEM's range
  std::string flip_method;                ///< "continuation (PD)" or "bisection on the period" and why
  double prediction_rms = 0.0;            ///< RMS one-step error of the rise on held-back DEM taps (cm)
  double prediction_relative = 0.0;       ///< prediction_rms / RMS of the DEM's rises there
  long long predicted = 0;                ///< tap pairs predicted
  std::vector<double> lambda1;            ///< λ1 per tap at the divergence values (nan: failed, see lambda_note)
  std::string lambda_note;
};

/// The DEM's results.
struct DemValidation {
  std::vector<double> values;
  std::vector<DemColumnResult> runs;      ///< per grid value (taps kept)
  FlipBracket bracket;
  bool flip_found = false;
  FlipRefinement flip;
  std::vector<double> divergence_values;  ///< the swept key's values with a twin run
  std::vector<double> divergence_rate;    ///< least-squares slope of ln d_n per tap (nan: not measurable)
  std::vector<std::string> divergence_note;
  long long steps = 0, particle_steps = 0, dem_runs = 0;
  double compute_seconds = 0.0;           ///< sum of the runs' wall times
};

struct ValidationResult {
  DemValidation dem;
  std::vector<ModelValidation> models;
  double wall_seconds = 0.0;
};

/// Runs the chain (validate(c) first).
ValidationResult run_validation(const ValidateConfig& c);

/// Writes dem_orbits.dat, models_orbits.dat, flips.dat, summary.dat and report.md (and with `plot`
/// validation.png) into `dir`: every file is written to a temporary first and all are renamed at the end,
/// so the set appears together. Returns the paths written.
std::vector<std::string> write_validation(const ValidateConfig& c, const ValidationResult& r, const Provenance& p,
                                          const std::string& dir, bool plot);

/// One line per grid value whose DEM run failed ("amplitude = 0.52: overlap_exceeded: ..."), for
/// stderr and report.md: those values' rows carry the status and are left out of periods, flips,
/// errors and fits.
std::vector<std::string> failed_run_lines(const ValidateConfig& c, const ValidationResult& r);

/// The table of the report (markdown), one row per model family.
std::string validation_table(const ValidateConfig& c, const ValidationResult& r);

}  // namespace tapdyn::app
