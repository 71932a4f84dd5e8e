// SPDX-License-Identifier: MIT
// tapdyn systems [NAME]: the catalogue.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/app/systems.hpp"

namespace tapdyn::tools {

cli::Subcommand add_systems(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("systems", "list the catalogue, or describe one system");
  sub->add_option("name", *name, "system to describe");
  return {sub, [name]() {
            std::cout << (name->empty() ? app::system_list() : app::system_description(*name));
            return cli::exit_ok;
          }};
}

const Registration register_systems{"systems", 10, add_systems};

}  // namespace tapdyn::tools
