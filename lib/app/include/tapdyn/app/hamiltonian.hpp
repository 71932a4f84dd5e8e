// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn hamiltonian` and `tapdyn invariants`: the runs of lib/hamiltonian (hamiltonian::run,
/// the invariant analysis) written as data files and drawn (columns: docs/methods/hamiltonian.md).
#include <string>

#include "tapdyn/app/report.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::app {

/// Trajectory table: t, H, the impulses, then the state (column names in the header).
void write_trajectory(const hamiltonian::RunOutput& out, Provenance p, AtomicFile& file);
/// The relative errors of the invariants and their summary in the header.
void write_invariant_errors(const hamiltonian::RunOutput& out, const hamiltonian::InvariantErrors& e,
                            const hamiltonian::InvariantSummary& s, Provenance p, AtomicFile& file);
/// Human-readable summary ending in "PASS" or "FAIL" lines.
std::string invariant_report(const hamiltonian::RunOutput& out, const hamiltonian::InvariantSummary& s, double tolerance);

/// Pictures: trajectories in the plane and the relative energy error on a log scale, from a
/// trajectory file written by write_trajectory.
void plot_trajectory(const std::string& data, const std::string& png, const hamiltonian::RunOutput& out);
/// The relative errors on a log scale, from a file written by write_invariant_errors.
void plot_invariant_errors(const std::string& data, const std::string& png, const hamiltonian::RunOutput& out);

/// A checked run (hamiltonian::resolve done, outputs checked) and where it goes.
struct HamiltonianOptions {
  hamiltonian::RunConfig config;  ///< resolved
  std::string output = "-";       ///< data file, "-" for stdout (`invariants`: "-" writes none)
  std::string plot;               ///< PNG drawn from `output`; empty: none
  std::string command_line;       ///< for the provenance
  double max_drift = 1e-3;        ///< `hamiltonian`: largest relative drift of a conserved invariant (> 0)
};
/// `tapdyn hamiltonian`: integrates and writes the trajectory (also when the run fails: the steps
/// before the failure, status in the header); the picture only after a successful run. The
/// invariants' drift is a verdict on the run, as in `invariants`: beyond `max_drift` the header
/// says so and the report is check_failed (exit 1), the trajectory still written.
RunReport run_hamiltonian(const HamiltonianOptions& o);
/// `tapdyn invariants`: integrates over [0, 10T] (config.integrate.steps already ×10), reports the
/// invariant errors (text) and writes their time series if `output` is a file (and draws them).
/// check_failed on FAIL.
RunReport run_invariants(const HamiltonianOptions& o, double tolerance);

}  // namespace tapdyn::app
