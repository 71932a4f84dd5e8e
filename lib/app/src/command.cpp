// SPDX-License-Identifier: MIT
#include "tapdyn/app/command.hpp"

#include <span>

#include "tapdyn/core/error.hpp"

namespace tapdyn::app {

void GivenFlags::reject(std::initializer_list<const char*> flags, const std::string& rest) const {
  for (const char* flag : flags)
    if (has(flag)) throw InvalidArgument(std::string(flag) + rest);
}

flows::IntegratorOptions IntegratorSpec::get() const {
  flows::IntegratorOptions o = options;
  o.method = flows::parse_method(stepper);
  flows::validate(o);
  return o;
}

flows::SectionRequest SectionSpec::request(const flows::AnyFlow& f, const flows::IntegratorOptions& io,
                                           const GivenFlags& given) const {
  flows::SectionRequest r;
  const auto& e = flows::info(f);
  const bool has_strobe = given.has("--strobe");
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

std::vector<std::vector<double>> checked_ics(const SystemInfo& e, std::vector<std::vector<double>> ics, bool one) {
  if (one && ics.size() > 1) throw InvalidArgument("--ic: give one initial condition");
  if (ics.empty()) ics.push_back(e.default_ic);
  for (const auto& ic : ics) e.check_ic(ic, "--ic");
  return ics;
}

int plot_variable(const SystemInfo& e, const std::string& name, int fallback) {
  if (name.empty()) return fallback;
  for (std::size_t i = 0; i < e.variables.size(); ++i)
    if (e.variables[i] == name) return static_cast<int>(i);
  throw InvalidArgument("--plot-var '" + name + "' is not a variable of " + e.name);
}

}  // namespace tapdyn::app
