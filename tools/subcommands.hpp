// SPDX-License-Identifier: MIT
#pragma once
// Subcommands register themselves: each tools/<name>.cpp defines its `add_<name>` and one
// `const Registration` beside it. main.cpp reads the registrations; there is no second list.
#include <span>
#include <string_view>

#include "tapdyn/core/cli.hpp"

namespace tapdyn::tools {

/// Builds a subcommand's CLI11 app (flags bound to its options) and its run function.
using AddSubcommand = cli::Subcommand (*)(CLI::App&);

struct SubcommandEntry {
  std::string_view name;  ///< the word after `tapdyn`
  int order;              ///< place in `tapdyn --help` (ascending)
  AddSubcommand add;
};

/// Registers a subcommand at static-initialisation time (tools/ files are compiled into the
/// executable, so every registration is linked).
struct Registration {
  Registration(std::string_view name, int order, AddSubcommand add);
};

/// Every registered subcommand, sorted by `order`.
std::span<const SubcommandEntry> registered_subcommands();

}  // namespace tapdyn::tools
