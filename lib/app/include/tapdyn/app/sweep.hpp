// SPDX-License-Identifier: MIT
#pragma once
/// Orbit-diagram sweeps and two-parameter scans of catalogue maps, in parallel
/// (OpenMP), byte-identical for any thread count, with contiguous shards and merge.
#include <string>
#include <vector>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/app/distributed.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::app {

/// What a sweep computes. Everything that changes the numbers is here; `threads` does not.
struct SweepConfig {
  std::string system;                      ///< catalogue name
  std::vector<Assignment> sets;            ///< fixed parameter overrides
  ParamRange param;                        ///< swept parameter and grid
  std::vector<std::vector<double>> ics;    ///< explicit initial conditions (default IC if empty and random_ics == 0)
  int random_ics = 0;                      ///< extra initial conditions drawn per grid value from the catalogue's box
  unsigned long long seed = 1;             ///< base seed of random_ics (each point seeded from seed, grid index, ic index)
  analysis::OrbitOptions orbit;            ///< transient, record, escape, period detection
  bool lyapunov = false;                   ///< add the leading exponent(s) as columns
  analysis::LyapunovOptions lyap{.iterations = 10000, .transient = 100, .exponents = 1, .blocks = 10,
                                 .escape_radius = 1e8};  ///< from each orbit's final state
  bool warm_start = false;                 ///< start each grid value from the previous value's final state
  bool descending = false;                 ///< visit the grid from TO down to FROM
  Shard shard;                             ///< contiguous slice of the grid (in visiting order)
  int threads = 0;                         ///< OpenMP threads (0: the runtime's default)
  distributed::Options dist;               ///< MPI ranks' checkpoint and --resume (docs/scaling.md)
};

/// Throws InvalidArgument naming the first bad field (unknown system or parameter,
/// endpoint outside the parameter's interval, IC of the wrong dimension, bad options,
/// --warm-start with a shard).
void validate(const SweepConfig& c);

/// Column names of the points file.
std::vector<std::string> sweep_columns(const SweepConfig& c);

/// Counts of orbit outcomes.
struct SweepSummary {
  long long orbits = 0, ok = 0, escaped = 0, non_finite = 0;
  std::string first_failure;  ///< message of the first orbit that was not ok
};

/// Runs the sweep and writes the points file (one row per recorded point of every orbit
/// whose status is ok) and, if `orbits` is given, the per-orbit table (every orbit, with
/// its status code). `base` carries tool and command line; the sweep adds its settings.
SweepSummary run_sweep(const SweepConfig& c, Provenance base, AtomicFile& points,
                       AtomicFile* orbits, bool show_progress);
/// run_sweep for a `c` that has passed validate(c): the sweep backend validates once, before
/// it opens its files.
SweepSummary run_validated_sweep(const SweepConfig& c, Provenance base, AtomicFile& points,
                                 AtomicFile* orbits, bool show_progress);

/// A two-parameter scan: period and leading exponent on the grid param × param2.
struct ScanConfig {
  std::string system;
  std::vector<Assignment> sets;
  ParamRange param, param2;                ///< outer and inner grid
  std::vector<double> ic;                  ///< initial condition (default IC if empty)
  analysis::OrbitOptions orbit;
  analysis::LyapunovOptions lyap{.iterations = 10000, .transient = 100, .exponents = 1, .blocks = 10,
                                 .escape_radius = 1e8};
  Shard shard;
  int threads = 0;
  distributed::Options dist;               ///< MPI ranks' checkpoint and --resume (docs/scaling.md)
};
void validate(const ScanConfig& c);
std::vector<std::string> scan_columns(const ScanConfig& c);
SweepSummary run_scan2d(const ScanConfig& c, Provenance base, AtomicFile& out, AtomicFile* status);

/// Joins shard files of one sweep or scan (any order) into the file the unsharded run
/// writes: checks that they come from the same command and that shards 1..N are each
/// present once. The merged header drops the shard line. Throws InvalidArgument otherwise.
void merge_shards(const std::vector<std::string>& inputs, AtomicFile& out);

}  // namespace tapdyn::app
