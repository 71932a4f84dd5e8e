// SPDX-License-Identifier: MIT
// tapdyn: one executable, git-style subcommands.
#include <gsl/gsl_errno.h>

#include <iterator>
#include <string_view>

#include "subcommands.hpp"
#include "tapdyn/core/version.hpp"

namespace {
struct Entry {
  std::string_view name;
  tapdyn::cli::Subcommand (*add)(CLI::App&);
};
// In the order of `tapdyn --help`.
constexpr Entry subcommands[] = {
    {"systems", tapdyn::tools::add_systems},         {"orbit", tapdyn::tools::add_orbit},
    {"sweep", tapdyn::tools::add_sweep},             {"lyapunov", tapdyn::tools::add_lyapunov},
    {"scan2d", tapdyn::tools::add_scan2d},           {"merge", tapdyn::tools::add_merge},
    {"periodic", tapdyn::tools::add_periodic},       {"continue", tapdyn::tools::add_continue},
    {"dem", tapdyn::tools::add_dem},                 {"bsr", tapdyn::tools::add_bsr},
    {"compare", tapdyn::tools::add_compare},         {"hamiltonian", tapdyn::tools::add_hamiltonian},
    {"invariants", tapdyn::tools::add_invariants},   {"poincare", tapdyn::tools::add_poincare},
    {"dimension", tapdyn::tools::add_dimension},
};
}  // namespace

int main(int argc, char** argv) {
  gsl_set_error_handler_off();  // GSL's default handler aborts; library code checks return codes.
  CLI::App app{"tapdyn: dynamical analysis of multibody (granular) flows.\n"
               "Reduced maps of a tapped granular column, orbit diagrams and Lyapunov spectra.\n"
               "Exit status: 0 success, 1 numerical failure, 2 usage or input error."};
  app.set_version_flag("--version", std::string("tapdyn ") + tapdyn::version + " (git " + tapdyn::git_hash + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  // When the first argument names a subcommand, only that one's options are built: building
  // all of them is 40 % of a short run's instructions (docs/performance.md). Anything else
  // (--help, --version, a typo) gets the full set, so help and errors are unchanged.
  const std::string_view first = argc > 1 ? std::string_view(argv[1]) : std::string_view();
  const Entry* chosen = nullptr;
  for (const Entry& e : subcommands)
    if (e.name == first) chosen = &e;
  std::vector<tapdyn::cli::Subcommand> subs;
  if (chosen != nullptr) {
    subs.push_back(chosen->add(app));
  } else {
    subs.reserve(std::size(subcommands));
    for (const Entry& e : subcommands) subs.push_back(e.add(app));
  }
  return tapdyn::cli::run_main(app, subs, argc, argv);
}
