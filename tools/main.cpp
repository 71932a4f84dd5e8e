// SPDX-License-Identifier: MIT
// tapdyn: one executable, git-style subcommands.
#include <gsl/gsl_errno.h>

#include "subcommands.hpp"
#include "tapdyn/core/version.hpp"

int main(int argc, char** argv) {
  gsl_set_error_handler_off();  // GSL's default handler aborts; library code checks return codes.
  CLI::App app{"tapdyn: dynamical analysis of multibody (granular) flows.\n"
               "Reduced maps of a tapped granular column, orbit diagrams and Lyapunov spectra.\n"
               "Exit status: 0 success, 1 numerical failure, 2 usage or input error."};
  app.set_version_flag("--version", std::string("tapdyn ") + tapdyn::version + " (git " + tapdyn::git_hash + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  std::vector<tapdyn::cli::Subcommand> subs{
      tapdyn::tools::add_systems(app), tapdyn::tools::add_orbit(app),  tapdyn::tools::add_sweep(app),
      tapdyn::tools::add_lyapunov(app), tapdyn::tools::add_scan2d(app), tapdyn::tools::add_merge(app),
      tapdyn::tools::add_periodic(app), tapdyn::tools::add_continue(app),
      tapdyn::tools::add_dem(app), tapdyn::tools::add_bsr(app), tapdyn::tools::add_compare(app),
      tapdyn::tools::add_hamiltonian(app), tapdyn::tools::add_invariants(app),
      tapdyn::tools::add_poincare(app), tapdyn::tools::add_dimension(app),
  };
  return tapdyn::cli::run_main(app, subs, argc, argv);
}
