// SPDX-License-Identifier: MIT
#include "tapdyn/app/systems.hpp"

#include <sstream>

#include "tapdyn/core/number.hpp"
#include "tapdyn/flows/catalogue.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app {

namespace {
void print_params(std::ostream& out, const std::vector<ParameterInfo>& ps) {
  for (const auto& p : ps)
    out << "    " << p.name << " = " << format_double(p.default_value) << "  in " << p.interval() << "  ["
        << p.units << "]  " << p.help << "\n";
}

// The built-in modules register when loaded; naming their catalogues here keeps them
// linked into every program that lists the systems.
void ensure_builtins() {
  (void)maps::map_catalogue();
  (void)flows::flow_catalogue();
}
}  // namespace

std::string system_list() {
  ensure_builtins();
  std::ostringstream out;
  const auto pad = [](const std::string& n) { return std::string(n.size() < 17 ? 17 - n.size() : 1, ' '); };
  for (const SystemInfo* e : SystemRegistry::instance().list()) {
    const std::string kind(to_string(e->kind));
    out << e->name << pad(e->name) << kind << std::string(kind.size() < 6 ? 6 - kind.size() : 1, ' ')
        << e->description << "\n";
  }
  out << "\n'tapdyn systems NAME' shows variables, parameters, ranges and units.\n";
  return out.str();
}

std::string system_description(const SystemInfo& e) {
  std::ostringstream out;
  out << e.name << (e.kind == SystemKind::map ? "" : " (" + std::string(to_string(e.kind)) + ")") << ": "
      << e.description << "\n  source: " << e.source << "\n  variables:";
  for (std::size_t i = 0; i < e.variables.size(); ++i)
    out << " " << e.variables[i] << (i < e.variable_units.size() ? " [" + e.variable_units[i] + "]" : "");
  out << "\n  default initial condition:";
  for (double v : e.default_ic) out << " " << format_double(v);
  if (e.parameters.empty()) {
    out << "\n  parameters: none\n";
  } else {
    out << "\n  parameters (--set NAME=VALUE; default, allowed interval, units):\n";
    print_params(out, e.parameters);
  }
  if (!e.physical.empty()) {
    out << "  physical parameters (instead of the above; converted, defaults for the rest):\n";
    print_params(out, e.physical);
  }
  if (e.kind == SystemKind::map && e.constant_det) out << "  det J is constant: the exponents sum to ln|det J|\n";
  if (e.forced) out << "  periodically forced: period " << e.forcing_period << "; --strobe PHASE samples it once per period\n";
  if (!e.divergence.empty()) out << "  div f = " << e.divergence << " (constant): the full Lyapunov spectrum sums to it\n";
  if (e.origin != "built-in")
    out << "  defined in: " << e.origin << (e.origin_hash.empty() ? "" : " (FNV-1a-64 " + e.origin_hash + ")") << "\n";
  return out.str();
}

std::string system_description(std::string_view name) {
  ensure_builtins();
  return system_description(SystemRegistry::instance().find(name));
}

}  // namespace tapdyn::app
