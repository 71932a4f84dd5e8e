// SPDX-License-Identifier: MIT
#pragma once
/// What the subcommand backends share: the flags a command line gave (to refuse those that do
/// not apply to the kind of system), the flow integrator and section as typed, the initial
/// conditions of a run and the variable a picture draws.
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/core/system.hpp"
#include "tapdyn/flows/catalogue.hpp"

namespace tapdyn::app {

/// The flags given on the command line, by their long name ("--lyapunov", "--plane", ...).
struct GivenFlags {
  std::set<std::string, std::less<>> names;
  bool has(std::string_view flag) const { return names.find(flag) != names.end(); }
  /// Throws InvalidArgument "FLAG<rest>" for the first of `flags` (in that order) that was given.
  void reject(std::initializer_list<const char*> flags, const std::string& rest) const;
};

/// The flow integrator as typed: --stepper NAME and the IntegratorOptions fields.
struct IntegratorSpec {
  std::string stepper = "dopri5";
  flows::IntegratorOptions options{};
  /// The options with the stepper's method; validated (InvalidArgument names the field).
  flows::IntegratorOptions get() const;
};

/// A section as typed: --plane EXPR | --strobe PHASE, --direction, --crossings, --transient,
/// --time, --interior-samples, --henon.
struct SectionSpec {
  std::string plane;
  double strobe = 0.0;
  std::string direction = "+";
  long long crossings = 1000;
  long long transient = 0;
  double time = 1e4;
  int interior_samples = 4;
  bool henon = false;
  /// The request on flow `f` (the plane parsed in its variables), validated. `given` says
  /// whether --strobe was given (its value has no "unset").
  flows::SectionRequest request(const flows::AnyFlow& f, const flows::IntegratorOptions& io,
                                const GivenFlags& given) const;
};

/// The initial conditions of a run on `e`: `ics`, or the catalogue's default if none; each
/// checked (SystemInfo::check_ic, as --ic). `one`: more than one is refused.
std::vector<std::vector<double>> checked_ics(const SystemInfo& e, std::vector<std::vector<double>> ics,
                                             bool one = false);

/// Index of variable `name` of `e` (what --plot-var picks), or `fallback` if `name` is empty.
/// Throws InvalidArgument "--plot-var 'NAME' is not a variable of SYSTEM".
int plot_variable(const SystemInfo& e, const std::string& name, int fallback);

}  // namespace tapdyn::app
