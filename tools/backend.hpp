// SPDX-License-Identifier: MIT
#pragma once
// What a tool needs to hand its bound flags to an app backend: the flags given on the command
// line and the run function (backend, then its status as the exit code).
#include <memory>

#include "tapdyn/app/command.hpp"
#include "tapdyn/core/cli.hpp"

namespace tapdyn::tools {

/// The flags given on the command line of `sub` (after parsing), for the backend's checks.
inline app::GivenFlags given_flags(const CLI::App& sub) {
  app::GivenFlags g;
  for (const CLI::Option* o : sub.get_options())
    if (o->count() > 0) g.names.insert(o->get_name());
  return g;
}

/// The subcommand `sub` whose flags bind into `*f`: its run records the flags given and calls
/// `backend(*f)`, the status giving the exit code (bad input throws: exit 2 from run_main).
template <class Command>
cli::Subcommand with_backend(CLI::App* sub, std::shared_ptr<Command> f, Status (*backend)(const Command&)) {
  return {sub, [sub, f, backend]() {
            f->given = given_flags(*sub);
            return cli::exit_code(backend(*f));
          }};
}

}  // namespace tapdyn::tools
