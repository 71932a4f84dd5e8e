// SPDX-License-Identifier: MIT
#pragma once
/// The `tapdyn dimension` backend: points from a file, a map's orbit or a flow's section, their
/// correlation dimension, the C(r) table, the report and the picture.
#include <string>

#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/app/command.hpp"
#include "tapdyn/core/cli.hpp"
#include "tapdyn/core/status.hpp"

namespace tapdyn::app {

/// What `tapdyn dimension` was given, as tools/dimension.cpp binds it.
struct DimensionCommand {
  cli::SystemFlags sys;                       ///< --system (or none with --input), --set, --ic, -o, --plot
  IntegratorSpec integrator;                  ///< flows
  SectionSpec section;                        ///< flows (--crossings and --transient come from --points, --transient)
  analysis::CorrelationDimensionOptions opt;  ///< radii and fit window
  std::string input, columns;                 ///< --input FILE, --columns X,Y
  long long points = 20000;                   ///< points generated with --system
  long long transient = 1000;                 ///< iterations (maps) or crossings (flows) dropped first
  GivenFlags given;                           ///< the flags given, to refuse those of another kind of system
};

/// Gathers the points, estimates D2, writes the table (-o) and picture (--plot) and prints the
/// report on stdout. Throws InvalidArgument before any output for bad input; not ok if the
/// source (orbit, section) or the estimate failed.
Status run_dimension_command(const DimensionCommand& c);

}  // namespace tapdyn::app
