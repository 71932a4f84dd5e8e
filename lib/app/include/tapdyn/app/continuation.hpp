// SPDX-License-Identifier: MIT
#pragma once
/// Periodic orbits and continuation on catalogue maps (by name): configuration, runs,
/// data files and reports for `tapdyn periodic` and `tapdyn continue`.
#include <string>
#include <vector>

#include "tapdyn/analysis/continuation.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::app {

/// `tapdyn periodic`: Newton from the given ICs and from random seeds in the catalogue box.
struct PeriodicConfig {
  std::string system;
  std::vector<Assignment> sets;
  std::vector<std::vector<double>> ics;
  int seeds = 0;                   ///< random seeds drawn from the catalogue's IC box
  unsigned long long seed = 1;     ///< base seed
  analysis::PeriodicOptions options;
};
void validate(const PeriodicConfig& c);

/// Distinct orbits found (dynamic-size copies for writing).
struct FoundOrbit {
  std::vector<Eigen::VectorXd> points;
  int period = 0;
  Eigen::VectorXcd multipliers;
  analysis::Stability stability = analysis::Stability::neutral;
  double residual = 0.0;
};
struct PeriodicRun {
  std::vector<FoundOrbit> orbits;
  int seeds_tried = 0, converged = 0;
};
PeriodicRun find_orbits(const PeriodicConfig& c);
/// Data file (one row per orbit point) and the text table for stdout.
void write_orbits(const PeriodicConfig& c, const PeriodicRun& r, Provenance p, AtomicFile& out);
std::string orbits_report(const PeriodicConfig& c, const PeriodicRun& r);

/// `tapdyn continue`.
struct ContinueConfig {
  std::string system;
  std::vector<Assignment> sets;
  std::string param;             ///< continued parameter (a map parameter of the catalogue)
  double from = 0.0, to = 0.0;   ///< interval
  double start = 0.0;            ///< parameter value of the initial condition
  std::vector<double> ic;        ///< initial guess of the orbit (default IC if empty)
  bool both_directions = false;  ///< also continue from the start towards lower values
  analysis::ContinuationOptions options;
};
void validate(const ContinueConfig& c);

struct ContinueRun {
  std::vector<analysis::ContinuationResult> results;  ///< one per direction
};
ContinueRun run_continuation(const ContinueConfig& c);
/// Branch file: branch, period, parameter, first orbit point, |μ_i| and arg μ_i,
/// stability code, event label (LP, PD, NS, BC, or '-').
void write_branches(const ContinueConfig& c, const ContinueRun& r, Provenance p, AtomicFile& out);
/// Events, cascade and Feigenbaum ratios as text; statuses of branches that failed.
std::string continuation_report(const ContinueConfig& c, const ContinueRun& r);
/// The branch drawn over the orbit diagram of the same interval.
/// `variable`: index of the state variable drawn (−1: the catalogue's usual one).
void plot_branches(const ContinueConfig& c, const std::string& branch_file, const std::string& png, int variable = -1);

}  // namespace tapdyn::app
