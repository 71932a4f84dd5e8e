// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn bsr`: the BSR continuum solver (lib/bsr) run on a DEM case file (data/cases/*.toml),
/// and its data files (columns: docs/methods/bsr.md).
#include <string>
#include <vector>

#include "tapdyn/app/dem_run.hpp"
#include "tapdyn/app/report.hpp"
#include "tapdyn/bsr/bsr.hpp"
#include "tapdyn/bsr/lagrangian.hpp"
#include "tapdyn/core/output_set.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::app {

/// Which solver runs the case: the mass-coordinate column (bsr/lagrangian.hpp) or the
/// paper's Eulerian central scheme (bsr/bsr.hpp, the default).
enum class BsrScheme { lagrangian, eulerian };
std::string to_string(BsrScheme s);
/// Parses "lagrangian" or "eulerian"; throws InvalidArgument naming `what`.
BsrScheme parse_bsr_scheme(const std::string& text, const std::string& what);

/// Settings of the continuum run that a DEM case does not have.
struct BsrCaseOptions {
  BsrScheme scheme = BsrScheme::eulerian;  // the Lagrangian scheme misses the issue-15 targets (docs/validation.md), so not the default
  bsr::lagrangian::Closure closure = bsr::lagrangian::Closure::contact;  ///< Lagrangian scheme only (Eulerian: kernel)
  long long cells_per_sphere = 4;      ///< Lagrangian scheme: cells per sphere q
  double m0 = 0.0;                     ///< stiffness divisor; 0: derived (kernel: hydrostatic_m0, column height N d; contact: 1)
  long long cells_per_radius = 5;      ///< r/h
  double courant = 0.0;                ///< Courant number of the step; 0: the scheme's default (Eulerian 0.5, Lagrangian 0.25)
  double height = 0.0;                 ///< grid top (cm); 0: N d + 2 cm
  double dissipation_velocity = 0.1;   ///< v_D (cm/s); 0.1, as BsrParams: bulk sloshing damped (docs/bsr.md)
  bool relax = true;                   ///< start from the relaxed static equilibrium (relax_column), not from ρ0 (H)
};

/// The continuum run of a case, for either scheme.
struct BsrCaseSetup {
  BsrScheme scheme = BsrScheme::eulerian;
  bool m0_given = false;                ///< m0 from the options (or a fit), not derived
  bsr::lagrangian::Params lparams;      ///< Lagrangian scheme
  bsr::lagrangian::State linitial;
  bsr::lagrangian::RelaxResult lrelax;  ///< kernel closure: the relaxed start (status not_run otherwise)
  bsr::BsrParams params;                ///< Eulerian scheme (diameter, m0 and the case's physics also for the Lagrangian)
  bsr::BsrState initial;
  bsr::RunOptions options;
  long long n_spheres = 0;
  bsr::RelaxResult relaxation;  ///< status not_run when BsrCaseOptions::relax is false
};
/// Builds the continuum run of a case (the DEM's validation applies: InvalidArgument naming the key).
/// The BSR column starts packed and at rest: a case with initial_gap != 0 is refused (InvalidArgument).
BsrCaseSetup build_bsr_case(const dem::DemCase& c, const BsrCaseOptions& o);

/// Runs the case with its scheme. For the Lagrangian scheme the result holds the sphere centres as
/// markers, the lab kinetic energy and mass N, and the per-tap events.
bsr::RunResult run_bsr_case(const BsrCaseSetup& s);

/// Adds the case, the solver settings and the references to a provenance block.
void describe_bsr(const dem::DemCase& c, const BsrCaseSetup& s, const bsr::RunResult& r, Provenance& p);
/// Every file `tapdyn bsr` can write into its directory (the OutputSet family).
const std::vector<std::string>& bsr_files();
/// Opens markers.dat (t, floor_y, y_1..y_N lab), energy.dat (t, KE, mass), fields.dat (t, y, rho,
/// u; lab y, blocks per output time; Eulerian scheme) or events.dat (per-tap events; Lagrangian
/// scheme) in `set`.
void write_bsr_outputs(const BsrCaseSetup& s, const bsr::RunResult& r, const Provenance& base, OutputSet& set);
/// One-paragraph summary for stdout.
std::string bsr_summary(const BsrCaseSetup& s, const bsr::RunResult& r);

/// The markers table (t, floor_y, y_1..y_N, lab frame): its columns and rows.
std::vector<std::string> marker_columns(long long n_spheres);
std::string marker_rows(const bsr::RunResult& r, long long n_spheres);

struct BsrOptions {
  CaseSource source;
  BsrCaseOptions options;
  std::string dir;            ///< output directory (created before the run, checked writable)
  std::string command_line;   ///< for the provenance
};
/// `tapdyn bsr`: builds the case, runs it and writes its files as one set, also after a numerical
/// failure (the records up to it; status and message in the report).
RunReport run_bsr(const BsrOptions& o);

}  // namespace tapdyn::app
