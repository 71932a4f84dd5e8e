// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn compare`: BSR against DEM on one case (paper Sec. 4.1, Figs. 4–6): trajectories, the maximum separation
/// S(t) = max_i |ỹ_i(t) − ŷ_i(t)| of eq. (10), normalised kinetic energies KE/KE_max, and a fit of
/// m0 by Brent's method (GSL) on ln m0. Definitions: docs/bsr.md, section 5.
#include <string>
#include <vector>

#include "tapdyn/app/bsr_run.hpp"
#include "tapdyn/app/report.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/dem/run.hpp"

namespace tapdyn::app {

/// The fit of m0 (named apart from fit.hpp's FitOptions/FitResult: two classes of one name in
/// tapdyn::app broke the one-definition rule, and the linker merged their copy assignments; found
/// by the ASan+UBSan suite as a misaligned std::string in FitOptions::operator=).
struct M0FitOptions {
  bool enabled = false;
  double low = 0.25;          ///< bracket [low, high] × m0_start
  double high = 4.0;
  long long scan_points = 9;  ///< log-spaced scan of the bracket that picks Brent's start triple
  long long max_iterations = 40;
  double tolerance = 1e-3;    ///< absolute tolerance on ln m0 (gsl_min_test_interval)
};
struct M0FitResult {
  Status status = Status::not_run;  ///< ok: converged inside the bracket; not_converged otherwise
  std::string message;
  double m0_start = 0.0, m0 = 0.0, misfit = 0.0;
  long long iterations = 0;         ///< Brent iterations (after the scan)
  std::vector<double> evaluated_m0, evaluated_misfit;  ///< every evaluation, in order
};

/// The comparison of one case.
struct Comparison {
  BsrCaseSetup setup;              ///< the BSR run (with the fitted m0 if fitted)
  bsr::RunResult bsr;
  dem::RunResult dem;
  std::vector<double> times;       ///< common output times (s)
  std::vector<double> separation;  ///< S(t) (cm)
  std::vector<long long> worst;    ///< the sphere index (1-based) attaining S
  std::vector<double> ke_dem, ke_bsr;  ///< kinetic energies (erg)
  double ke_max_dem = 0.0, ke_max_bsr = 0.0;
  double max_separation = 0.0, time_of_max = 0.0;
  double misfit = 0.0;             ///< √(mean over times and spheres of (ỹ − ŷ)²) / d
  double ke_max_difference = 0.0;  ///< max_t |KE_dem/KE_max,dem − KE_bsr/KE_max,bsr|
  double ke_rms_difference = 0.0;  ///< its RMS over the output times
  M0FitResult fit;
};

/// S(t) of eq. (10) and the misfit of two trajectory tables (rows of N heights at the same times):
/// fills times, separation, worst, max_separation, time_of_max, misfit. Throws InvalidArgument on a
/// size mismatch. A BSR run that stopped early is compared up to its last record.
void separation(const std::vector<double>& times, const std::vector<double>& dem_y, const std::vector<double>& bsr_y,
                long long n, double diameter, Comparison& c);
/// The trajectory misfit of the BSR at m0 against a DEM run (d units, as Comparison::misfit); a BSR
/// run that fails counts only up to its failure plus a penalty of 10 d per missing record.
double misfit_at(const dem::DemCase& c, const BsrCaseOptions& o, const dem::RunResult& dem_run, double m0);

/// Runs the DEM and the BSR on the case (the BSR sampled at the DEM's output times), optionally
/// fitting m0 first. When fitting with BsrCaseOptions::height = 0 the grid top is N d/√low + 2 cm, room
/// for the tallest hydrostatic column of the bracket; an m0 whose column does not relax counts as a
/// misfit of 10 d. If the DEM run fails numerically (Comparison::dem.status != ok) nothing else is
/// computed. Throws InvalidArgument for bad settings or a case the BSR does not support.
Comparison compare(const dem::DemCase& c, const BsrCaseOptions& o, const M0FitOptions& fit);

/// Every file `tapdyn compare` can write into its directory, data and pictures (the OutputSet family).
const std::vector<std::string>& comparison_files();
/// Opens separation.dat, ke.dat, summary.dat (and fit.dat when fitted) in `set`, plus the DEM
/// trajectories (dem_trajectories.dat: t, y_1..y_N) and the BSR markers (bsr_markers.dat: t,
/// floor_y, y_1..y_N).
void write_comparison(const dem::DemCase& c, const Comparison& r, const Provenance& base, OutputSet& set);
/// compare_trajectories.png (trajectories, S/d beneath) and compare_ke.png (KE/KE_max of both).
std::vector<std::string> plot_comparison(const dem::DemCase& c, const Comparison& r, const std::string& dir);
std::string comparison_summary(const Comparison& r);

struct CompareOptions {
  CaseSource source;
  BsrCaseOptions options;
  M0FitOptions fit;
  std::string dir;            ///< output directory, created after the DEM run worked
  bool plot = false;          ///< also draw the pictures (gnuplot checked before the runs)
  std::string command_line;   ///< for the provenance
};
/// `tapdyn compare`: runs both and writes the files as one set (nothing if the DEM run fails; the
/// records up to a BSR failure otherwise). Bad input throws before the runs.
RunReport run_compare(const CompareOptions& o);

}  // namespace tapdyn::app
