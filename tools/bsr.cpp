// SPDX-License-Identifier: MIT
// tapdyn bsr: the BSR continuum model (paper eq. 8) of a tapped column, from a DEM case file.
#include <filesystem>
#include <iostream>
#include <memory>

#include "bsr_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/bsr/output.hpp"
#include "tapdyn/core/error.hpp"

namespace tapdyn::tools {

cli::Subcommand add_bsr(CLI::App& app) {
  auto f = std::make_shared<BsrCaseFlags>();
  auto* sub = app.add_subcommand("bsr", "BSR integro-PDE of a tapped column (central differences, SSP-RK3)");
  sub->footer("Example: tapdyn bsr --case data/cases/fig4.toml -o out/bsr4\n"
              "Writes markers.dat, energy.dat, fields.dat into DIR (docs/bsr.md). Exit 1 on a numerical\n"
              "failure (the records up to it are written).");
  add_bsr_case_flags(*sub, *f);
  return {sub, [f]() {
            dem::DemCase c = f->case_file.empty() ? dem::DemCase{} : dem::load_case(f->case_file);
            for (const auto& s : f->sets) dem::apply_setting(c, s);
            f->finish();
            const bsr::CaseSetup setup = bsr::build(c, f->options);
            const std::filesystem::path dir(f->dir);
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) throw IoError("cannot create output directory '" + f->dir + "': " + ec.message());
            check_writable((dir / "markers.dat").string(), "output directory");
            const bsr::RunResult r = bsr::run_case(setup);
            std::cout << bsr::summary(setup, r);
            Provenance p{"bsr", cli::command_line(), {}, {}};
            bsr::describe(c, setup, r, p);
            for (const auto& file : bsr::write_outputs(setup, r, p, f->dir)) cli::inform("bsr", "wrote " + file);
            if (r.status != Status::ok) {
              cli::inform("bsr", "error: " + r.message);
              return cli::exit_failure;
            }
            return cli::exit_ok;
          }};
}

const Registration register_bsr{"bsr", 100, add_bsr};

}  // namespace tapdyn::tools
