// SPDX-License-Identifier: MIT
// tapdyn compare: the DEM and the BSR model on one case (paper Figs. 4-6), S(t) of eq. (10), KE/KE_max, m0 fit.
#include <memory>

#include "bsr_flags.hpp"
#include "report.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/compare.hpp"

namespace tapdyn::tools {

cli::Subcommand add_compare(CLI::App& app) {
  struct Flags : BsrCaseFlags {
    bool plot = false;
    app::M0FitOptions fit;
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
            f->finish();
            return finish("compare",
                          app::run_compare({{f->case_file, f->sets}, f->options, f->fit, f->dir, f->plot, cli::command_line()}));
          }};
}

const Registration register_compare{"compare", 110, add_compare};

}  // namespace tapdyn::tools
