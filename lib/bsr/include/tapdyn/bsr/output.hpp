// SPDX-License-Identifier: MIT
#pragma once
/// A BSR run of a DEM case file (data/cases/*.toml), and its data files (columns: docs/bsr.md).
#include <string>
#include <vector>

#include "tapdyn/bsr/bsr.hpp"
#include "tapdyn/bsr/lagrangian.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::bsr {

/// Which solver runs the case: the mass-coordinate column (lagrangian.hpp) or the
/// paper's Eulerian central scheme (bsr.hpp, the default).
enum class Scheme { lagrangian, eulerian };
std::string to_string(Scheme s);
/// Parses "lagrangian" or "eulerian"; throws InvalidArgument naming `what`.
Scheme parse_scheme(const std::string& text, const std::string& what);

/// Settings of the continuum run that a DEM case does not have.
struct CaseOptions {
  Scheme scheme = Scheme::eulerian;  // the Lagrangian scheme misses the issue-15 targets (docs/validation.md), so not the default
  lagrangian::Closure closure = lagrangian::Closure::contact;  ///< Lagrangian scheme only (Eulerian: kernel)
  long long cells_per_sphere = 4;      ///< Lagrangian scheme: cells per sphere q
  double m0 = 0.0;                     ///< stiffness divisor; 0: derived (kernel: hydrostatic_m0, column height N d; contact: 1)
  long long cells_per_radius = 5;      ///< r/h
  double courant = 0.0;                ///< Courant number of the step; 0: the scheme's default (Eulerian 0.5, Lagrangian 0.25)
  double height = 0.0;                 ///< grid top (cm); 0: N d + 2 cm
  double dissipation_velocity = 0.1;   ///< v_D (cm/s); 0.1, as BsrParams: bulk sloshing damped (docs/bsr.md)
  bool relax = true;                   ///< start from the relaxed static equilibrium (relax_column), not from ρ0 (H)
};
/// Calls v(name, ref, help) for every field.
template <class V>
void visit_fields(CaseOptions& o, V&& v) {
  v("m0", o.m0, "kernel factor m0 (dimensionless); 0: the hydrostatic value (column height N d)");
  v("cells_per_radius", o.cells_per_radius, "grid cells per sphere radius r/h");
  v("courant", o.courant, "Courant number of the time step, <= 1");
  v("height", o.height, "grid top above the floor (cm); 0: N d + 2 cm");
  v("dissipation_velocity", o.dissipation_velocity, "v_D (cm/s) of the smoothed dissipation switch");
  v("relax", o.relax, "start from the relaxed static equilibrium (true) or from the linear profile (false)");
}

struct CaseSetup {
  Scheme scheme = Scheme::eulerian;
  bool m0_given = false;           ///< m0 from the options (or a fit), not derived
  lagrangian::Params lparams;      ///< Lagrangian scheme
  lagrangian::State linitial;
  lagrangian::RelaxResult lrelax;  ///< kernel closure: the relaxed start (status not_run otherwise)
  BsrParams params;                ///< Eulerian scheme (diameter, m0 and the case's physics also for the Lagrangian)
  BsrState initial;
  RunOptions options;
  long long n_spheres = 0;
  RelaxResult relaxation;  ///< status not_run when CaseOptions::relax is false
};
/// Builds the continuum run of a case (the DEM's validation applies: InvalidArgument naming the key).
/// The BSR column starts packed and at rest: a case with initial_gap != 0 is refused (InvalidArgument).
CaseSetup build(const dem::DemCase& c, const CaseOptions& o);

/// Runs the case with its scheme. For the Lagrangian scheme the result holds the sphere centres as
/// markers, the lab kinetic energy and mass N; `events` (if given) gets the per-tap events.
RunResult run_case(const CaseSetup& s, std::vector<lagrangian::TapEvents>* events = nullptr);

/// Adds the case, the solver settings and the references to a provenance block.
void describe(const dem::DemCase& c, const CaseSetup& s, const RunResult& r, Provenance& p);
/// Writes markers.dat (t, y0, y_1..y_N lab), energy.dat (t, KE, mass), fields.dat (t, y, rho, u; lab y,
/// blocks per output time; Eulerian scheme) or events.dat (per-tap events; Lagrangian scheme) into
/// `dir` (must exist). Returns the paths.
std::vector<std::string> write_outputs(const CaseSetup& s, const RunResult& r, const Provenance& base,
                                       const std::string& dir);
/// One-paragraph summary for stdout.
std::string summary(const CaseSetup& s, const RunResult& r);

}  // namespace tapdyn::bsr
