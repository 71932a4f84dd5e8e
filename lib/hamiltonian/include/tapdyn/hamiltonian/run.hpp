// SPDX-License-Identifier: MIT
#pragma once
/// Runs behind `tapdyn hamiltonian` and `tapdyn invariants`: a system and a scheme chosen by
/// name, built-in or TOML initial data, trajectory and invariant-error tables, pictures.
#include <cstdint>
#include <string>
#include <vector>

#include "tapdyn/core/table.hpp"
#include "tapdyn/hamiltonian/integrate.hpp"

namespace tapdyn::hamiltonian {

/// Everything a run needs, as given on the command line or in a case file.
struct RunConfig {
  std::string system;         ///< vortices, magnets, bec (default: from the case file, else vortices)
  std::string scheme;         ///< see scheme_names(); default: from the case file, else gauss4
  std::string config;         ///< built-in initial data: ngon:N, random:N, collapse (vortices, bec), line:N (magnets)
  std::string case_file;      ///< TOML case file (data/cases/); flags given explicitly override it
  IntegrateOptions integrate; ///< dt, steps, record_every
  bool dt_given = false, steps_given = false;
  long long seed = 1;           ///< seed of random:N
  bool kirchhoff_units = false; ///< vortices and bec: interaction c = 1/(2π) instead of 1
  double omega0 = 1.0;          ///< bec: precession rate at the centre
  double radius = 1.0;          ///< bec: Thomas–Fermi radius R
  double trap = 0.0;            ///< magnets: harmonic trap coefficient
  int space_dimension = 1;      ///< magnets: n
};

/// The scheme names a system accepts (first: the default).
std::vector<std::string> scheme_names(const std::string& system);

/// A finished run: the trajectory and what it was run with.
struct RunOutput {
  RunConfig config;            ///< after defaults and the case file were applied
  IntegrateResult result;
  std::vector<double> gamma;
  int order = 0;               ///< the scheme's order
  bool symplectic = false;
  Conserved conserved;
  std::vector<std::string> state_columns;  ///< names of the state coordinates
  std::vector<std::string> references;     ///< methods' and systems' sources
};

/// Resolves defaults and the case file, validates everything (InvalidArgument naming the
/// flag or key), builds the system and the initial state.
RunConfig resolve(const RunConfig& c);
/// Integrates; the status of the result says whether it worked (never throws on numerical failure).
RunOutput run(const RunConfig& resolved);

/// Trajectory table: t, H, the impulses, then the state (column names in the header).
void write_trajectory(const RunOutput& out, Provenance p, AtomicFile& file);

/// Relative errors of the invariants: |H − H0|/|H0| (absolute if H0 = 0); impulses relative to
/// the sum of the absolute contributions at t = 0 (Σ|γ_k||z_k| for the linear, Σ|γ_k||z_k|² for
/// the angular impulse), so an impulse that vanishes has a meaningful scale.
struct InvariantErrors {
  std::vector<double> t, energy, linear, angular;
};
InvariantErrors invariant_errors(const RunOutput& out);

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
void write_invariant_errors(const RunOutput& out, const InvariantErrors& e, const InvariantSummary& s,
                            Provenance p, AtomicFile& file);
/// Human-readable summary ending in "PASS" or "FAIL" lines.
std::string invariant_report(const RunOutput& out, const InvariantSummary& s, double tolerance);

/// Pictures: trajectories in the plane and the invariant errors on a log scale, from a
/// trajectory file written by write_trajectory.
void plot_trajectory(const std::string& data, const std::string& png, const RunOutput& out);
/// The relative errors on a log scale, from a file written by write_invariant_errors.
void plot_invariant_errors(const std::string& data, const std::string& png, const RunOutput& out);

}  // namespace tapdyn::hamiltonian
