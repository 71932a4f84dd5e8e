// SPDX-License-Identifier: MIT
#pragma once
/// Fitting a reduced model (com-map, holmes, tapped-ball, tapped-ball-2e) to the DEM column's
/// section data (taps.dat of `tapdyn dem`, or a dem-column sweep file) by nonlinear least squares
/// on one-step (tap-to-tap) residuals: GSL multifit_nlinear, trust region with Levenberg–Marquardt
/// steps, standard errors from the Jacobian at the optimum. Definitions (which observables, how the
/// section data map to each model's state, what is fitted and what is fixed): docs/methods/fit.md.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/dem/sections.hpp"

namespace tapdyn::app {

/// How a fit ended. Codes are written in the `status` column of fit files.
enum class FitStatus : int {
  converged = 0,      ///< GSL's test on the step, gradient or cost was met; standard errors meaningful
  not_converged = 1,  ///< iteration limit reached, or GSL could not take a step (the numbers are not a result)
  singular = 2,       ///< JᵀJ is (numerically) singular, or the residuals have a kink at the optimum: no standard errors
  too_few = 3,        ///< fewer residuals than fitted parameters (sweep rows only; a single fit throws)
};
std::string_view to_string(FitStatus s);
constexpr int code(FitStatus s) { return static_cast<int>(s); }

/// The reduced models that can be fitted: "com-map", "holmes", "tapped-ball", "tapped-ball-2e".
const std::vector<std::string>& fit_model_names();
/// Throws InvalidArgument "unknown model 'X'; known: ... (did you mean 'Y'?)" unless `model` is one.
void check_fit_model(const std::string& model);

/// The physical tap of the DEM case, in the DEM's units (cm, s). Every name carries its unit,
/// so that the com-map's SI amplitude (m) cannot be given here by mistake: the com-map's
/// conversion γ = 2ω²a(1+e)N/g is a ratio of a·ω² to g and is computed with both in cm.
struct FitPhysical {
  double a_cm = 0.15;      ///< tap amplitude a (cm)
  double tau_s = 0.05;     ///< tap duration τ (s); ω = π/τ
  double T_s = 0.1;        ///< tap period T = 1/f (s)
  double g_cm_s2 = 981.0;  ///< gravitational acceleration (cm/s²)
  double e = 0.9;          ///< the spheres' restitution coefficient (case key restitution)
  double N = 20;           ///< spheres in the column (case key n_spheres)
  double min_flight_s = 5e-4;  ///< the DEM's min_flight (s): the tapped-ball's events() use the same take-off rule
};
/// The physical tap of a DEM case: a_cm = amplitude, tau_s = tap_duration, T_s = 1/frequency,
/// g_cm_s2 = gravity, e = restitution, N = n_spheres, min_flight_s = min_flight (the case's units).
FitPhysical physical_of(const dem::DemCase& c);
/// The names of FitPhysical's fields as --set keys, with their units: a_cm (cm), tau_s (s), T_s (s),
/// g_cm_s2 (cm/s^2), e (1), N (1).
const std::vector<std::pair<std::string, std::string>>& fit_physical_keys();
/// Sets one key of FitPhysical; throws InvalidArgument naming the key: unknown, or a unit-less
/// spelling of a key that has a unit ("a": use a_cm; the DEM data are in cm), or out of range.
void set_physical(FitPhysical& p, const std::string& key, double value);

/// Options of a fit. Defaults: the model's fitted parameters (docs/methods/fit.md), the model's
/// observables, per-observable weights estimated from a first fit.
struct FitOptions {
  FitPhysical physical;                  ///< fixed physical parameters (from the data file's header unless set)
  std::vector<std::string> observables;  ///< observables compared (empty: the model's default set)
  std::vector<std::string> free;         ///< fixed parameters to fit as well (e.g. a_cm: an effective amplitude)
  std::vector<std::pair<std::string, double>> fixed;    ///< fitted parameters held at a value instead
  std::vector<std::pair<std::string, double>> initial;  ///< starting values (default: the physical conversion)
  std::vector<std::pair<std::string, double>> sigma;    ///< known noise σ of an observable (its unit): weight 1/σ, no estimate
  /// Com height of the column at rest (cm), the tapped-ball's h = 0. NaN: the com_y_start of the
  /// first tap in the data (the settled column before the first tap).
  double rest_height_cm = std::numeric_limits<double>::quiet_NaN();
  /// A tap's start state counts as at rest (the tapped-ball's (0, 0)) when the com's highest
  /// reach max(h, 0) + v²/2g is below this (cm). Default 1e-3 cm = d/200: a settled column's com
  /// jitters by ~1e-5 cm and 0.03 cm/s (4.6e-7 cm of reach); a landing column has v ~ −18 cm/s.
  double rest_tolerance_cm = 1e-3;
  int max_iterations = 200;              ///< trust-region iterations before not_converged
  double xtol = 1e-8;                    ///< GSL test on the relative step |δp| <= xtol (|p| + xtol); GSL's suggested 1e-8
  double gtol = 1e-8;                    ///< GSL test on the scaled gradient ‖Jᵀf‖∞ <= gtol max(½‖f‖², 1)
  double ftol = 0.0;                     ///< GSL's test on the cost change (unused by GSL 2.7's driver)
  /// Singular if the reciprocal condition number of J (rcond of JᵀJ's Cholesky factor) is below
  /// this: with ε = 2.2e-16 and finite-difference Jacobians good to ~√ε, 1e-10 on JᵀJ is the level
  /// at which the smallest direction is noise.
  double rcond_min = 1e-10;
};
/// Throws InvalidArgument naming the field (unknown observable or parameter, σ <= 0, iterations < 1, ...).
void validate(const std::string& model, const FitOptions& o);

/// Result of a fit. Parameters are in the model's units (docs/methods/fit.md).
struct FitResult {
  FitStatus status = FitStatus::not_converged;
  std::string message;                   ///< why the status is what it is
  std::string model;
  std::vector<std::string> names;        ///< fitted parameters, in order
  std::vector<std::string> units;        ///< their units
  std::vector<double> params;            ///< fitted values
  std::vector<double> std_errors;        ///< sqrt(diag(s² (JᵀJ)⁻¹)); 0 when status != converged
  std::vector<double> initial;           ///< starting values used
  Eigen::MatrixXd covariance;            ///< s² (JᵀJ)⁻¹ (gsl_multifit_nlinear_covar), s² = χ²/dof
  std::vector<std::string> observables;  ///< compared observables, in order
  std::vector<std::string> observable_units;
  std::vector<double> sigma;             ///< weight scale of each observable (its unit): known or estimated
  std::vector<double> rms;               ///< residual RMS of each observable at the optimum (its unit)
  Eigen::MatrixXd residuals;             ///< predicted − observed, one row per step, one column per observable
  std::vector<long long> steps;          ///< tap number n of each step (the step n → n + 1)
  long long taps_used = 0;               ///< distinct taps entering the residuals
  long long n_residuals = 0;             ///< residuals (steps × observables)
  long long dof = 0;                     ///< n_residuals − fitted parameters
  double chi2 = 0.0;                     ///< Σ (r/σ)² at the optimum
  double reduced_chi2 = 0.0;             ///< χ²/dof (s²)
  int iterations = 0;                    ///< of the final (weighted) fit
  // What the prediction needs besides the parameters:
  FitOptions options;                    ///< the options after defaults (physical, observables)
  double rest_height_cm = 0.0;           ///< used rest height (tapped-ball models)
};

/// Fits `model` to the taps (one run: consecutive tap numbers; a gap ends a step sequence).
/// Throws InvalidArgument for an unknown model or option, and for too few steps ("needs at least
/// K steps for P parameters"); a numerical failure is the result's status.
FitResult fit_model(const std::string& model, const std::vector<dem::TapSection>& taps, const FitOptions& o = {});

/// One step of the model from the DEM data: the state taken from taps[i] (and taps[i+1] for the
/// com-map and holmes, whose velocity is the next impact's), the observables it predicts and the
/// DEM's values of them. `defined` is false when the step needs taps beyond the end or across a gap.
struct OneStep {
  bool defined = false;
  long long tap = 0;                ///< taps[i].tap
  Eigen::VectorXd predicted;        ///< in the order of fit.observables
  Eigen::VectorXd observed;
};
OneStep predict_one_step(const FitResult& fit, const std::vector<dem::TapSection>& taps, std::size_t i);
/// Same with the parameters given by name (every fitted name of the model; others as in `o`).
OneStep predict_one_step(const std::string& model, const std::vector<std::pair<std::string, double>>& params,
                         const std::vector<dem::TapSection>& taps, std::size_t i, const FitOptions& o = {});

/// One-step prediction error of a fitted model on other taps (e.g. held back from the fit).
struct OneStepError {
  long long steps = 0;
  std::vector<std::string> observables;
  std::vector<double> rms;          ///< per observable (its unit)
  std::vector<double> rms_scaled;   ///< rms / fit.sigma (1 means as good as on the fitted taps' noise scale)
};
OneStepError one_step_error(const FitResult& fit, const std::vector<dem::TapSection>& taps);

/// Section data read from a file: a taps.dat (one group) or a dem-column sweep file (one group
/// per sweep value), each with the case's physical parameters from the header.
struct SectionGroup {
  double value = 0.0;                   ///< the sweep value (0 for a taps.dat)
  int run_status = 0;                   ///< the sweep row's status (0 ok)
  FitPhysical physical;                 ///< the case of this group (the swept key set to value)
  std::vector<dem::TapSection> taps;
};
struct SectionData {
  std::string path;
  bool sweep = false;
  std::string param;                    ///< swept case key (sweep files)
  std::string param_unit;               ///< its unit ("cm", "s", "Hz", "1", ...)
  std::vector<SectionGroup> groups;
};
/// Reads section data; throws InvalidArgument if the file is not a taps.dat or a dem-column sweep
/// file (names the column or header line that is missing), IoError if unreadable.
SectionData read_section_data(const std::string& path);

/// The physical value the model's effective parameter is compared with (the published conversion,
/// docs/methods/fit.md): com-map gamma ↔ 2ω²a(1+e)N/g, rho ↔ e; holmes gamma ↔ 2ω²a(1+e)/g,
/// alpha ↔ e; tapped-ball e ↔ e, e_launch ↔ e, a_cm ↔ a. NaN for a parameter with no counterpart.
double physical_counterpart(const std::string& model, const std::string& param, const FitPhysical& p);

/// A weighted straight line effective = slope · physical + intercept over the converged values.
struct ScalingLine {
  std::string param;
  long long points = 0;
  double slope = 0.0, slope_se = 0.0, intercept = 0.0, intercept_se = 0.0;
  double ratio_mean = 0.0, ratio_se = 0.0;  ///< weighted mean of effective/physical and its standard error
  bool regression = false;                  ///< false if the physical value does not vary (ratio only)
};

/// The whole command: fit every group of `data`, write the table (one row per group) with provenance.
struct FitRunConfig {
  std::string model;
  std::string input;
  FitOptions options;                   ///< options.physical is overridden per group by the file, then by `sets`
  std::vector<std::pair<std::string, double>> sets;  ///< --set of physical keys (with units)
  long long skip = 0;                   ///< taps left out at the start of each group (transient)
};
struct FitRunSummary {
  std::vector<FitResult> fits;          ///< one per group
  std::vector<double> values;           ///< the groups' sweep values
  std::vector<ScalingLine> scaling;     ///< sweep files: per fitted parameter with a counterpart
  std::string text;                     ///< human-readable summary (stdout)
  bool sweep = false;
  std::string param_label;              ///< the sweep value's axis label, e.g. "amplitude (cm)"
};
/// Throws InvalidArgument for bad input (before writing anything). Writes the table to `out` for a
/// sweep (every value, with its status) or a converged single fit; nothing for a single fit that
/// failed (its status is in the summary). The caller commits `out`.
FitRunSummary run_fit(const FitRunConfig& c, const SectionData& data, Provenance base, AtomicFile& out);
/// Picture of a fit file: each fitted parameter against the sweep value with error bars, and its
/// physical counterpart (a single fit: the parameters with error bars).
void plot_fit(const std::string& data, const std::string& png, const FitRunSummary& s, const std::string& title);

}  // namespace tapdyn::app
