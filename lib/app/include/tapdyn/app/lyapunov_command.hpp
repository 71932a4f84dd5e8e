// SPDX-License-Identifier: MIT
#pragma once
/// The `tapdyn lyapunov` backend: the spectrum of a map (per iteration) or of a flow (per unit
/// time), dispatched on the system's kind, with its report, data file and picture.
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/app/command.hpp"
#include "tapdyn/core/cli.hpp"
#include "tapdyn/core/status.hpp"

namespace tapdyn::app {

/// What `tapdyn lyapunov` was given, as tools/lyapunov.cpp binds it.
struct LyapunovCommand {
  cli::SystemFlags sys;             ///< --system, --set, --ic, -o, --plot
  analysis::LyapunovOptions opt;    ///< --iterations (maps), --transient, --exponents, --blocks, --escape-radius
  IntegratorSpec integrator;        ///< flows
  double time = 1e4;                ///< --time: flows' averaging time (time units)
  double interval = 1.0;            ///< --interval: flows' time between QR steps (time units)
  GivenFlags given;                 ///< the flags given, to refuse those of another kind of system
};

/// Runs the spectra from every initial condition, prints the table on stdout, writes -o and
/// --plot. Throws InvalidArgument before any output for bad input; Status::ok if every run is ok.
Status run_lyapunov_command(const LyapunovCommand& c);

}  // namespace tapdyn::app
