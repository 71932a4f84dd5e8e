// SPDX-License-Identifier: MIT
#pragma once
// Flag binders shared by the subcommands that integrate flows (poincare, lyapunov, sweep,
// dimension): they bind into the app's IntegratorSpec and SectionSpec, which the backends read.
#include "backend.hpp"
#include "tapdyn/app/command.hpp"
#include "tapdyn/core/cli.hpp"

namespace tapdyn::tools {

/// Integrator flags: --stepper, --rtol, --atol, --initial-dt, --max-dt.
inline void add_integrator_flags(CLI::App& app, app::IntegratorSpec& s) {
  app.add_option("--stepper", s.stepper, "flow integrator: dopri5 (Dormand-Prince 5(4), dense output) or rkf78 (Fehlberg 7(8))")
      ->default_str("dopri5");
  cli::bind_fields(app, s.options);
}

/// Section flags: --plane EXPR | --strobe PHASE, --direction, --crossings (if `with_crossings`),
/// --time, --interior-samples, --henon; --transient is left to the caller (add_section_transient).
inline void add_section_flags(CLI::App& app, app::SectionSpec& s, long long default_crossings,
                              bool with_crossings = true) {
  s.crossings = default_crossings;
  app.add_option("--plane", s.plane, "section hyperplane: a linear equation in the variable names, e.g. z=27, x+y=0, 2*x-y=1")
      ->type_name("EXPR");
  app.add_option("--strobe", s.strobe, "stroboscopic section of a forced flow at forcing phase PHASE (rad, 0 <= PHASE < 2 pi)")
      ->type_name("PHASE");
  app.add_option("--direction", s.direction, "crossings counted: + (n.x increasing), - (decreasing) or both")
      ->default_str("+");
  if (with_crossings) cli::bind_option(app, "crossings", s.crossings, "crossings recorded per orbit (after the transient)");
  cli::bind_option(app, "time", s.time, "integration-time limit per orbit (time units)");
  cli::bind_option(app, "interior_samples", s.interior_samples,
                   "sign checks of n.x - c inside each step (two crossings in one step are still found)");
  app.add_flag("--henon", s.henon,
               "locate crossings by Henon's trick (integrate the last piece with n.x as the independent variable) "
               "instead of Brent's method on the interpolant");
}
inline void add_section_transient(CLI::App& app, app::SectionSpec& s) {
  cli::bind_option(app, "transient", s.transient, "crossings dropped first");
}

}  // namespace tapdyn::tools
