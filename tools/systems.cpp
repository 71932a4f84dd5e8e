// SPDX-License-Identifier: MIT
// tapdyn systems [NAME]: the catalogue.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/app/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/runtime_system.hpp"

namespace tapdyn::tools {

cli::Subcommand add_systems(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("systems", "list the catalogue, or describe one system");
  auto file = std::make_shared<std::string>();
  sub->add_option("name", *name, "system to describe (file:FILE: an equation file)");
  sub->add_option("--system-file", *file, "describe the system of an equation file (docs/user-systems.md)")
      ->type_name("FILE");
  return {sub, [name, file]() {
            if (!file->empty() && !name->empty()) throw InvalidArgument("give a NAME or --system-file FILE, not both");
            if (!file->empty()) *name = load_system_file(*file);
            else if (name->starts_with("file:")) *name = load_system_file(name->substr(5));
            std::cout << (name->empty() ? app::system_list() : app::system_description(*name));
            return cli::exit_ok;
          }};
}

const Registration register_systems{"systems", 10, add_systems};

}  // namespace tapdyn::tools
