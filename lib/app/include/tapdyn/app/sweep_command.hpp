// SPDX-License-Identifier: MIT
#pragma once
/// The `tapdyn sweep` backend: one request for maps, flows and the DEM column, dispatched on
/// the system's kind (run_sweep, run_flow_sweep, run_dem_sweep), with its files and picture.
#include <string>

#include "tapdyn/app/command.hpp"
#include "tapdyn/app/dem_sweep.hpp"
#include "tapdyn/app/sweep.hpp"
#include "tapdyn/core/cli.hpp"
#include "tapdyn/core/status.hpp"

namespace tapdyn::app {

/// What `tapdyn sweep` was given, as tools/sweep.cpp binds it.
struct SweepCommand {
  cli::SystemFlags sys;             ///< --system, --set, --ic, -o, --plot, --threads
  std::string param;                ///< --param NAME=FROM:TO:COUNT[:log]
  std::string shard = "1/1";        ///< --shard K/N
  std::string orbits;               ///< --orbits FILE (maps)
  std::string plot_var;             ///< --plot-var NAME
  long long seed = 1;               ///< --seed (maps' random initial conditions)
  SweepConfig map;                  ///< the map sweep's options (--transient, --max-period, ... also read by the others)
  IntegratorSpec integrator;        ///< flows
  SectionSpec section;              ///< flows
  std::string case_file;            ///< --case FILE (dem-column)
  DemSweepConfig dem;               ///< --taps (dem-column)
  GivenFlags given;                 ///< the flags given, to refuse those of another kind of system
};

/// Runs the sweep of `c.sys.system` (a map, a flow, or dem-column), writes the data files and
/// the picture and reports on stderr. Throws InvalidArgument (a flag that does not apply to the
/// system's kind, bad values) before any output is written. Status::ok when the files are written.
Status run_sweep_command(const SweepCommand& c);

}  // namespace tapdyn::app
