// SPDX-License-Identifier: MIT
#pragma once
/// Orbit diagrams of flows: the section points of each orbit versus one parameter, in
/// parallel (OpenMP), byte-identical for any thread count.
#include <string>
#include <vector>

#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/flows/catalogue.hpp"

namespace tapdyn::app {

/// What a flow sweep computes. Everything that changes the numbers is here; `threads` does not.
struct FlowSweepConfig {
  std::string system;                    ///< flow catalogue name
  std::vector<Assignment> sets;          ///< fixed parameter overrides
  ParamRange param;                      ///< swept parameter and grid
  std::vector<std::vector<double>> ics;  ///< initial conditions (the catalogue's if empty)
  flows::SectionRequest section;         ///< plane or strobe, crossings, transient, time limit, integrator
  Shard shard;                           ///< contiguous slice of the grid
  int threads = 0;                       ///< OpenMP threads (0: the runtime's default)
};

/// Throws InvalidArgument naming the first bad field (unknown flow or parameter, endpoint
/// outside the parameter's interval, IC of the wrong dimension, bad section settings).
void validate(const FlowSweepConfig& c);

/// Column names: the parameter, ic, crossing, t, direction, the variables.
std::vector<std::string> flow_sweep_columns(const FlowSweepConfig& c);

/// Counts of orbit outcomes.
struct FlowSweepSummary {
  long long orbits = 0, ok = 0, short_of_crossings = 0, failed = 0;
  std::string first_failure;  ///< message of the first orbit that was not ok (grid order)
};

/// Runs the sweep: every grid value of the shard and every IC, each orbit from its IC at
/// t = 0 (no warm start), and writes one row per recorded crossing. An orbit that reaches
/// the time limit keeps the crossings it found; the header counts the outcomes. Each grid
/// value is computed independently and the rows are written in grid order, so the file does
/// not depend on the number of threads.
FlowSweepSummary run_flow_sweep(const FlowSweepConfig& c, Provenance base, AtomicFile& out);
/// run_flow_sweep for a `c` that has passed validate(c) (the sweep backend validates once).
FlowSweepSummary run_validated_flow_sweep(const FlowSweepConfig& c, Provenance base, AtomicFile& out);

}  // namespace tapdyn::app
