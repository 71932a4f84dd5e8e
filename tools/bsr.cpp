// SPDX-License-Identifier: MIT
// tapdyn bsr: the BSR continuum model (paper eq. 8) of a tapped column, from a DEM case file.
#include <memory>

#include "bsr_flags.hpp"
#include "report.hpp"
#include "subcommands.hpp"

namespace tapdyn::tools {

cli::Subcommand add_bsr(CLI::App& app) {
  auto f = std::make_shared<BsrCaseFlags>();
  auto* sub = app.add_subcommand("bsr", "BSR integro-PDE of a tapped column (central differences, SSP-RK3)");
  sub->footer("Example: tapdyn bsr --case data/cases/fig4.toml -o out/bsr4\n"
              "Writes markers.dat, energy.dat, fields.dat into DIR (docs/bsr.md). Exit 1 on a numerical\n"
              "failure (the records up to it are written).");
  add_bsr_case_flags(*sub, *f);
  return {sub, [f]() {
            f->finish();
            return finish("bsr", app::run_bsr({{f->case_file, f->sets}, f->options, f->dir, cli::command_line()}));
          }};
}

const Registration register_bsr{"bsr", 100, add_bsr};

}  // namespace tapdyn::tools
