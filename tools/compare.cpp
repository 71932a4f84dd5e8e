// SPDX-License-Identifier: MIT
// tapdyn compare: the DEM and the BSR model on one case (paper Figs. 4-6), S(t) of eq. (10), KE/KE_max, m0 fit.
#include <filesystem>
#include <iostream>
#include <memory>

#include "bsr_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/bsr/compare.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"

namespace tapdyn::tools {

cli::Subcommand add_compare(CLI::App& app) {
  struct Flags : BsrCaseFlags {
    bool plot = false;
    bsr::FitOptions fit;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("compare", "DEM against the BSR continuum model on one case: S(t) (eq. 10), KE, m0 fit");
  sub->footer("Example: tapdyn compare --case data/cases/fig4.toml -o out/cmp4 --fit-m0 --plot\n"
              "Writes separation.dat (t, S, S/d), ke.dat (KE and KE/KE_max of both), dem_trajectories.dat,\n"
              "bsr_markers.dat, summary.dat (m0, max S/d, misfit, KE agreement) and with --fit-m0 fit.dat;\n"
              "--plot adds compare_trajectories.png and compare_ke.png (docs/bsr.md). Exit 1 if the BSR run\n"
              "fails numerically (the records up to the failure are written), or if the DEM run does (nothing\n"
              "written).");
  add_bsr_case_flags(*sub, *f);
  sub->add_flag("--plot", f->plot, "also draw compare_trajectories.png and compare_ke.png (gnuplot, pngcairo)");
  sub->add_flag("--fit-m0", f->fit.enabled, "fit m0 (Brent on ln m0, GSL) to minimise the RMS trajectory misfit");
  sub->add_option("--fit-low", f->fit.low, "fit bracket: lower factor of the starting m0 (default 0.25)");
  sub->add_option("--fit-high", f->fit.high, "fit bracket: upper factor of the starting m0 (default 4)");
  return {sub, [f]() {
            dem::DemCase c = f->case_file.empty() ? dem::DemCase{} : dem::load_case(f->case_file);
            for (const auto& s : f->sets) dem::apply_setting(c, s);
            f->finish();
            if (f->plot) require_gnuplot();
            const std::filesystem::path dir(f->dir);
            check_output_directory(f->dir);
            const bsr::Comparison r = bsr::compare(c, f->options, f->fit);
            if (r.dem.status != Status::ok) {
              cli::inform("compare", "error: DEM run: " + r.dem.message + "; nothing written");
              return cli::exit_failure;
            }
            std::cout << bsr::summary(r);
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) throw IoError("cannot create output directory '" + f->dir + "': " + ec.message());
            Provenance p{"compare", cli::command_line(), {}, {}};
            bsr::describe(c, r.setup, r.bsr, p);
            for (const auto& file : bsr::write_comparison(c, r, p, f->dir)) cli::inform("compare", "wrote " + file);
            if (f->plot)
              for (const auto& png : bsr::plot_comparison(c, r, f->dir)) cli::inform("compare", "wrote " + png);
            if (r.bsr.status != Status::ok) {
              cli::inform("compare", "error: BSR run: " + r.bsr.message);
              return cli::exit_failure;
            }
            return cli::exit_ok;
          }};
}

const Registration register_compare{"compare", 110, add_compare};

}  // namespace tapdyn::tools
