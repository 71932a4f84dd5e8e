// SPDX-License-Identifier: MIT
// tapdyn dem: discrete element run of a tapped column of spheres (paper Secs. 2 and 4.1).
#include <memory>

#include "report.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/dem_run.hpp"

namespace tapdyn::tools {

cli::Subcommand add_dem(CLI::App& app) {
  struct Flags {
    std::string case_file;
    std::vector<std::string> sets;
    std::string dir;
    bool plot = false;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("dem", "Discrete element simulation of a tapped column of spheres (Walton-Braun, leapfrog)");
  sub->footer("Example: tapdyn dem --case data/cases/fig5.toml --set duration=1 -o out/fig5 --plot\n"
              "Writes trajectories.dat, com.dat, energy.dat, taps.dat (and with --plot trajectories.png, ke.png)\n"
              "into DIR and prints a summary. Case keys: see docs/dem.md. Exit 1 if the overlap limit is exceeded.");
  sub->add_option("--case", f->case_file, "case file (TOML, flat key = value); default: the built-in Fig. 6 case")
      ->type_name("FILE");
  sub->add_option("--set", f->sets, "KEY=VALUE: override a case key (repeatable)")->type_name("KEY=VALUE");
  sub->add_option("-o,--output", f->dir, "output directory (created if missing)")->required()->type_name("DIR");
  sub->add_flag("--plot", f->plot, "also draw trajectories.png and ke.png (gnuplot, pngcairo)");
  return {sub, [f]() {
            return finish("dem", app::run_dem({{f->case_file, f->sets}, f->dir, f->plot, true, cli::command_line()}));
          }};
}

const Registration register_dem{"dem", 90, add_dem};

}  // namespace tapdyn::tools
