// SPDX-License-Identifier: MIT
#pragma once
// Flags shared by the subcommands that integrate flows (poincare, lyapunov, sweep, dimension).
#include <string>

#include "tapdyn/core/cli.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/flows/catalogue.hpp"

namespace tapdyn::tools {

/// Integrator flags: --stepper, --rtol, --atol, --initial-dt, --max-dt.
struct IntegratorFlags {
  std::string stepper = "dopri5";
  flows::IntegratorOptions options{};
  void add(CLI::App& app) {
    app.add_option("--stepper", stepper, "flow integrator: dopri5 (Dormand-Prince 5(4), dense output) or rkf78 (Fehlberg 7(8))")
        ->default_str("dopri5");
    cli::bind_fields(app, options);
  }
  flows::IntegratorOptions get() const {
    flows::IntegratorOptions o = options;
    o.method = flows::parse_method(stepper);
    flows::validate(o);
    return o;
  }
};

/// Section flags: --plane EXPR | --strobe PHASE, --direction, --crossings, --transient, --time,
/// --interior-samples. `transient_flag` false leaves --transient to the caller.
struct SectionFlags {
  std::string plane;
  double strobe = 0.0;
  bool strobe_given = false;
  std::string direction = "+";
  long long crossings = 1000;
  long long transient = 0;
  double time = 1e4;
  int interior_samples = 4;
  bool henon = false;
  CLI::Option* strobe_opt = nullptr;
  void add(CLI::App& app, long long default_crossings, bool with_crossings = true) {
    crossings = default_crossings;
    app.add_option("--plane", plane, "section hyperplane: a linear equation in the variable names, e.g. z=27, x+y=0, 2*x-y=1")
        ->type_name("EXPR");
    strobe_opt = app.add_option("--strobe", strobe, "stroboscopic section of a forced flow at forcing phase PHASE (rad, 0 <= PHASE < 2 pi)")
                     ->type_name("PHASE");
    app.add_option("--direction", direction, "crossings counted: + (n.x increasing), - (decreasing) or both")
        ->default_str("+");
    if (with_crossings) cli::bind_option(app, "crossings", crossings, "crossings recorded per orbit (after the transient)");
    cli::bind_option(app, "time", time, "integration-time limit per orbit (time units)");
    cli::bind_option(app, "interior_samples", interior_samples,
                     "sign checks of n.x - c inside each step (two crossings in one step are still found)");
    app.add_flag("--henon", henon,
                 "locate crossings by Henon's trick (integrate the last piece with n.x as the independent variable) "
                 "instead of Brent's method on the interpolant");
  }
  void add_transient(CLI::App& app) { cli::bind_option(app, "transient", transient, "crossings dropped first"); }
  flows::SectionRequest request(const flows::AnyFlow& f, const flows::IntegratorOptions& io) const {
    flows::SectionRequest r;
    const auto& e = flows::info(f);
    const bool has_strobe = strobe_opt != nullptr && strobe_opt->count() > 0;
    if (plane.empty() && !has_strobe) throw InvalidArgument("flow " + e.name + " needs --plane EXPR or --strobe PHASE");
    if (!plane.empty() && has_strobe) throw InvalidArgument("give only one of --plane and --strobe");
    if (!plane.empty()) r.plane = flows::parse_plane(plane, e.variables);
    if (has_strobe) r.strobe_phase = strobe;
    r.options.integrator = io;
    r.options.direction = flows::parse_direction(direction);
    r.options.interior_samples = interior_samples;
    r.options.henon = henon;
    r.crossings = crossings;
    r.transient = transient;
    r.time_limit = time;
    flows::validate(r, f);
    return r;
  }
};

}  // namespace tapdyn::tools
