// SPDX-License-Identifier: MIT
#pragma once
/// Runs behind `tapdyn hamiltonian` and `tapdyn invariants`: a system and a scheme chosen by
/// name, built-in or TOML initial data, the trajectory and its invariant errors.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/hamiltonian/integrate.hpp"
#include "tapdyn/hamiltonian/schemes.hpp"

namespace tapdyn::hamiltonian {

/// Everything a run needs, as given on the command line or in a case file.
struct RunConfig {
  std::string system;         ///< vortices, magnets, bec (default: from the case file, else vortices)
  std::string scheme;         ///< see scheme_names(); default: from the case file, else gauss4
  std::string config;         ///< built-in initial data: ngon:N, random:N, collapse (vortices, bec), line:N (magnets)
  std::string case_file;      ///< TOML case file (data/cases/); flags given explicitly override it
  IntegrateOptions integrate; ///< dt, steps, record_every
  long long seed = 1;           ///< seed of random:N
  bool kirchhoff_units = false; ///< vortices and bec: interaction c = 1/(2π) instead of 1
  double omega0 = 1.0;          ///< bec: precession rate at the centre (1/time unit)
  double radius = 1.0;          ///< bec: Thomas–Fermi radius R (length unit)
  double trap = 0.0;            ///< magnets: harmonic trap coefficient (1/time unit²)
  int space_dimension = 1;      ///< magnets: n
  /// Settings given on the command line, by key (visit_fields names, plus "record_every" and
  /// "seed"); the case file fills every other key it sets. Not compared with defaults, so
  /// `--omega0 1` wins over a case file's omega0.
  std::set<std::string> given;
};

/// Calls v(key, ref, help) for every setting that a flag (--key, '_' as '-') and a case-file key
/// share: one list, so both get the same type and range checks (setting_error).
template <class V>
void visit_fields(RunConfig& c, V&& v) {
  v("system", c.system, "vortices, magnets or bec (default: the case file's, else vortices)");
  v("scheme", c.scheme, "integrator, from the list below (default: the case file's, else gauss4)");
  v("config", c.config, "built-in initial data: ngon:N, random:N, collapse; magnets: line:N (default ngon:3, line:3)");
  v("dt", c.integrate.dt, "time step (system time units; negative: backwards)");
  v("steps", c.integrate.steps, "number of steps");
  v("kirchhoff_units", c.kirchhoff_units, "vortices: interaction 1/(2 pi) (circulations) instead of 1");
  v("omega0", c.omega0, "bec: precession rate at the trap centre (1/time unit)");
  v("radius", c.radius, "bec: Thomas-Fermi radius R (length unit)");
  v("trap", c.trap, "magnets: harmonic trap coefficient (1/time unit^2; 0: none)");
  v("space_dimension", c.space_dimension, "magnets: dimension n of space (1, 2, 3)");
}

/// What is wrong with setting `key` of `c` ("must be > 0" and the like), or nothing. The checks
/// of one key, whether it came from a flag or a case file.
std::optional<std::string> setting_error(std::string_view key, const RunConfig& c);

/// True for point magnets (positions and velocities in n dimensions; the others are planar).
inline bool is_magnets(const System& s) { return std::holds_alternative<PointMagnets>(s); }
/// Coordinates per particle position: n for magnets, 2 for (BEC) vortices in the plane.
inline int space_dimension(const System& s) {
  if (const auto* m = std::get_if<PointMagnets>(&s)) return m->space_dimension;
  return 2;
}

/// A finished run: the trajectory and what it was run with.
struct RunOutput {
  RunConfig config;            ///< after defaults and the case file were applied
  System system;               ///< the system as built (its kind decides the columns)
  IntegrateResult result;
  std::vector<double> gamma;
  int order = 0;               ///< the scheme's order
  bool symplectic = false;
  Conserved conserved;
  std::vector<std::string> state_columns;  ///< names of the state coordinates
  std::vector<std::string> references;     ///< methods' and systems' sources
};

/// Resolves defaults and the case file (each key it sets fills a setting not in `c.given`),
/// validates everything (InvalidArgument naming the flag, or the case file and key), builds the
/// system and the initial state.
RunConfig resolve(const RunConfig& c);
/// Integrates; the status of the result says whether it worked (never throws on numerical failure).
RunOutput run(const RunConfig& resolved);

/// Relative errors of the invariants: |H − H0|/|H0| (absolute if H0 = 0); impulses relative to
/// the sum of the absolute contributions at t = 0 (Σ|γ_k||z_k| for the linear, Σ|γ_k||z_k|² for
/// the angular impulse), so an impulse that vanishes has a meaningful scale.
struct InvariantErrors {
  std::vector<double> t, energy, linear, angular;
};
InvariantErrors invariant_errors(const RunOutput& out);

/// Empty if every conserved invariant's relative error (invariant_errors) stays <= `max_drift`
/// over the run; else "H drifted by 2.5 (relative, max at t = 2.2) > 0.001" for the worst one.
std::string drift_message(const RunOutput& out, double max_drift);

/// Summary of `tapdyn invariants`: the configured run is [0, 10T], T = steps·dt/10.
struct InvariantSummary {
  double max_energy_T = 0.0;     ///< max |ΔH/H| over [0, T]
  double max_energy_10T = 0.0;   ///< max |ΔH/H| over [0, 10T]
  double ratio = 0.0;            ///< their ratio (≈ 1 for a bounded error, ≈ 10 for linear drift)
  double slope = 0.0;            ///< least-squares slope of ΔH/H against t over [0, 10T] (per time unit)
  double max_linear = 0.0;       ///< max relative linear-impulse error (if conserved, else 0)
  double max_angular = 0.0;      ///< max relative angular-impulse error (if conserved, else 0)
  bool pass = false;             ///< every conserved invariant's max error over [0, 10T] ≤ tolerance
};
InvariantSummary summarise(const RunOutput& out, const InvariantErrors& e, double tolerance);
/// (The tables, the report and the pictures of these results: lib/app, tapdyn/app/hamiltonian.hpp.)

}  // namespace tapdyn::hamiltonian
