// SPDX-License-Identifier: MIT
// tapdyn systems [NAME]: the catalogue.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/flows/catalogue.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::tools {

namespace {
void print_params(const std::vector<maps::ParameterInfo>& ps) {
  for (const auto& p : ps) {
    std::cout << "    " << p.name << " = " << format_double(p.default_value) << "  in " << p.interval() << "  ["
              << p.units << "]  " << p.help << "\n";
  }
}
}  // namespace

cli::Subcommand add_systems(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("systems", "list the catalogue, or describe one system");
  sub->add_option("name", *name, "system to describe");
  return {sub, [name]() {
            if (name->empty()) {
              const auto pad = [](const std::string& n) { return std::string(n.size() < 17 ? 17 - n.size() : 1, ' '); };
              for (const auto& e : maps::map_catalogue()) std::cout << e.name << pad(e.name) << "map   " << e.description << "\n";
              for (const auto& e : flows::flow_catalogue())
                std::cout << e.name << pad(e.name) << "flow  " << e.description << "\n";
              std::cout << "\n'tapdyn systems NAME' shows variables, parameters, ranges and units.\n";
              return cli::exit_ok;
            }
            if (flows::is_flow(*name)) {
              const auto& e = flows::find_flow(*name);
              std::cout << e.name << " (flow): " << e.description << "\n  source: " << e.source << "\n  variables:";
              for (const auto& v : e.variables) std::cout << " " << v;
              std::cout << "\n  default initial condition:";
              for (double v : e.default_ic) std::cout << " " << format_double(v);
              if (e.parameters.empty()) {
                std::cout << "\n  parameters: none\n";
              } else {
                std::cout << "\n  parameters (--set NAME=VALUE; default, allowed interval, units):\n";
                print_params(e.parameters);
              }
              if (e.forced) std::cout << "  periodically forced: period 2 pi/omega; --strobe PHASE samples it once per period\n";
              if (!e.divergence.empty())
                std::cout << "  div f = " << e.divergence << " (constant): the full Lyapunov spectrum sums to it\n";
              return cli::exit_ok;
            }
            bool is_map = false;
            std::string known;
            for (const auto& m : maps::map_catalogue()) {
              is_map = is_map || m.name == *name;
              known += (known.empty() ? "" : ", ") + m.name;
            }
            for (const auto& fl : flows::flow_catalogue()) known += ", " + fl.name;
            if (!is_map) throw InvalidArgument("unknown system '" + *name + "'; known: " + known);
            const auto& e = maps::find_map(*name);
            std::cout << e.name << ": " << e.description << "\n  source: " << e.source << "\n  variables:";
            for (const auto& v : e.variables) std::cout << " " << v;
            std::cout << "\n  default initial condition:";
            for (double v : e.default_ic) std::cout << " " << format_double(v);
            std::cout << "\n  parameters (--set NAME=VALUE; default, allowed interval, units):\n";
            print_params(e.parameters);
            if (!e.physical.empty()) {
              std::cout << "  physical parameters (instead of the above; converted, defaults for the rest):\n";
              print_params(e.physical);
            }
            if (e.constant_det) std::cout << "  det J is constant: the exponents sum to ln|det J|\n";
            return cli::exit_ok;
          }};
}

}  // namespace tapdyn::tools
