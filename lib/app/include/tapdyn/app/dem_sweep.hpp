// SPDX-License-Identifier: MIT
#pragma once
/// The DEM column stepped tap to tap as a system for sweeps: for each value of a case key, a run of
/// periodic taps, its section events per tap (lib/dem/sections.hpp) and the period of the tap
/// sequence. Parallel over values (OpenMP) and over MPI ranks (mpirun), byte-identical for any
/// thread and rank count, shardable, resumable (--resume).
#include <string>
#include <vector>

#include "tapdyn/analysis/sequence_period.hpp"
#include "tapdyn/app/distributed.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/dem/sections.hpp"

namespace tapdyn::app {

struct DemSweepConfig {
  dem::DemCase base;                      ///< the case (file and --set); its floor must be `periodic`
  ParamRange param;                       ///< swept case key (a real-valued key, in the case's units) and grid
  long long taps = 200;                   ///< taps per value; the run lasts tap_start + taps/frequency
  long long transient = 50;               ///< taps left out of the period detection and the picture (kept in the file)
  analysis::SequencePeriodOptions period; ///< period detection on the section vectors of the taps after the transient
  Shard shard;                            ///< contiguous slice of the grid
  int threads = 0;                        ///< OpenMP threads (0: the runtime's default)
  distributed::Options dist;              ///< MPI ranks' checkpoint and --resume (docs/scaling.md)
};
/// Throws InvalidArgument naming the key or field: unknown key, a key that is not a real number
/// (n_spheres, floor, title, write_*), a floor other than periodic, taps < 1, transient outside
/// [0, taps), an endpoint the case rejects (e.g. amplitude < 0), bad period options, a shard.
void validate(const DemSweepConfig& c);

/// One value's result: its status, the run's message, the taps and the detected period.
struct DemColumnResult {
  Status status = Status::not_run;
  std::string message;
  std::vector<dem::TapSection> taps;
  int period = 0;            ///< of the section vectors after the transient; 0: none up to max_period
  long long steps = 0;       ///< leapfrog steps of the run
  long long n_spheres = 0;
  double wall_seconds = 0.0;
};
/// Runs the column of case `c` for `taps` periodic taps and detects the period of the vectors
/// (com_y_start, com_v_start, rise = com_y_apex − com_y_start, v_takeoff, phase_impact, v_impact)
/// of the taps after `transient`. `v0_shift` (cm/s) is added to every sphere's initial velocity (a
/// perturbed twin run for divergence estimates; 0: the case as given).
DemColumnResult run_dem_column(const dem::DemCase& c, long long taps, long long transient,
                               const analysis::SequencePeriodOptions& period, double v0_shift = 0.0);

/// Sets real-valued case key `key` of `c` to v (units of the case: cm, g, s); throws InvalidArgument
/// naming the key if it is unknown (listing the keys) or not a real number (listing the real ones).
void set_case_key(dem::DemCase& c, const std::string& key, double v);

/// The section vector used for period detection and fitting (see run_dem_column).
Eigen::VectorXd section_vector(const dem::TapSection& s);

/// Column names of the sweep file: PARAM, status, period, then taps.dat's columns.
std::vector<std::string> dem_sweep_columns(const DemSweepConfig& c);

struct DemSweepSummary {
  long long values = 0, ok = 0, failed = 0;
  long long steps = 0, particle_steps = 0;
  double compute_seconds = 0.0;  ///< sum over values of the runs' wall times
  std::string first_failure;
  std::vector<int> periods;      ///< per value of the (shard's) grid, in grid order
};
/// Runs the sweep and writes the file: one row per tap of every value (status 0), or one row of
/// zeros with the status code for a value whose run failed (overlap limit exceeded).
DemSweepSummary run_dem_sweep(const DemSweepConfig& c, Provenance base, AtomicFile& out);
/// run_dem_sweep for a `c` that has passed validate(c) (the sweep backend validates once).
DemSweepSummary run_validated_dem_sweep(const DemSweepConfig& c, Provenance base, AtomicFile& out);

/// Orbit diagram of a DEM sweep file: the rise of each tap after the transient against PARAM.
void plot_dem_sweep(const std::string& data, const std::string& png, const std::string& title,
                    const std::string& param_label, long long transient);

}  // namespace tapdyn::app
