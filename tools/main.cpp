// SPDX-License-Identifier: MIT
// tapdyn: one executable, git-style subcommands (each registered in its own tools/<name>.cpp).
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "subcommands.hpp"
#include "tapdyn/app/distributed.hpp"
#include "system_file.hpp"
#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/version.hpp"

int main(int argc, char** argv) {
  using tapdyn::tools::SubcommandEntry;
  gsl_set_error_handler_off();  // GSL's default handler aborts; library code checks return codes.
  // MPI only when launched by mpirun (docs/scaling.md); otherwise nothing happens here.
  tapdyn::app::distributed::Session mpi(&argc, &argv);
  tapdyn::set_system_file_loader(tapdyn::tools::load_system_file_for_cli);  // --system-file (lib/usersys)
  CLI::App app{"tapdyn: dynamical analysis of multibody (granular) flows.\n"
               "Reduced maps of a tapped granular column, orbit diagrams and Lyapunov spectra.\n"
               "Exit status: 0 success, 1 numerical failure, 2 usage or input error."};
  app.set_version_flag("--version", std::string("tapdyn ") + tapdyn::version + " (git " + tapdyn::git_hash + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  const auto entries = tapdyn::tools::registered_subcommands();
  // When the first argument names a subcommand, only that one's options are built: building
  // all of them is 40 % of a short run's instructions (docs/performance.md). Anything else
  // (--help, --version, a typo) gets the full set, so help and errors are unchanged.
  const std::string_view first = argc > 1 ? std::string_view(argv[1]) : std::string_view();
  const SubcommandEntry* chosen = nullptr;
  for (const SubcommandEntry& e : entries)
    if (e.name == first) chosen = &e;
  if (chosen == nullptr && !first.empty() && first.front() != '-') {
    // An unknown word where a subcommand belongs: name it and the nearest subcommand.
    std::vector<std::string> names;
    std::string known;
    for (const SubcommandEntry& e : entries) {
      if (e.name.starts_with("__")) continue;  // hidden (tapdyn __flags, for the tests)
      names.emplace_back(e.name);
      known += (known.empty() ? "" : ", ") + std::string(e.name);
    }
    const std::string near = tapdyn::nearest_name(first, names);
    std::cerr << "tapdyn: error: unknown subcommand '" << first << "'"
              << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "; known: " << known
              << " (see 'tapdyn --help')\n";
    return mpi.finish(tapdyn::cli::exit_usage);
  }
  std::vector<tapdyn::cli::Subcommand> subs;
  if (chosen != nullptr) {
    subs.push_back(chosen->add(app));
  } else {
    subs.reserve(entries.size());
    for (const SubcommandEntry& e : entries) subs.push_back(e.add(app));
  }
  return mpi.finish(tapdyn::cli::run_main(app, subs, argc, argv));
}
