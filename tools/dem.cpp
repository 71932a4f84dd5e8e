// SPDX-License-Identifier: MIT
// tapdyn dem: discrete element run of a tapped column of spheres (paper Secs. 2 and 4.1).
#include <filesystem>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/dem/output.hpp"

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
            dem::DemCase c = f->case_file.empty() ? dem::DemCase{} : dem::load_case(f->case_file);
            for (const auto& s : f->sets) dem::apply_setting(c, s);
            const dem::DemSetup setup = dem::build(c);
            if (f->plot) require_gnuplot();
            // Check the directory before the run; create it only after a successful one.
            const std::filesystem::path dir(f->dir);
            check_output_directory(f->dir);
            dem::RunOptions opt = setup.options;
            opt.progress = true;
            const dem::RunResult r = dem::run(setup.params, setup.y0, setup.v0, opt);
            std::cout << dem::summary(c, r);
            if (r.status != Status::ok) {
              cli::inform("dem", "error: " + r.message + "; nothing written");
              return cli::exit_failure;
            }
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) throw IoError("cannot create output directory '" + f->dir + "': " + ec.message());
            Provenance p{"dem", cli::command_line(), {}, {}};
            dem::describe(c, r, p);
            for (const auto& file : dem::write_outputs(c, r, p, f->dir)) cli::inform("dem", "wrote " + file);
            if (f->plot)
              for (const auto& png : dem::plot_outputs(c, r, f->dir)) cli::inform("dem", "wrote " + png);
            return cli::exit_ok;
          }};
}

const Registration register_dem{"dem", 90, add_dem};

}  // namespace tapdyn::tools
