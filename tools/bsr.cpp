// SPDX-License-Identifier: MIT
// tapdyn bsr: the BSR continuum model (paper eq. 8) of a tapped column, from a DEM case file.
#include <filesystem>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/bsr/output.hpp"
#include "tapdyn/core/error.hpp"

namespace tapdyn::tools {

cli::Subcommand add_bsr(CLI::App& app) {
  struct Flags {
    std::string case_file;
    std::vector<std::string> sets;
    std::string dir;
    bsr::CaseOptions options;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("bsr", "BSR integro-PDE of a tapped column (central differences, SSP-RK3)");
  sub->footer("Example: tapdyn bsr --case data/cases/fig4.toml -o out/bsr4\n"
              "Writes markers.dat, energy.dat, fields.dat into DIR (docs/bsr.md). Exit 1 on a numerical\n"
              "failure (the records up to it are written).");
  sub->add_option("--case", f->case_file, "case file (TOML, as for tapdyn dem); default: the built-in Fig. 6 case")
      ->type_name("FILE");
  sub->add_option("--set", f->sets, "KEY=VALUE: override a case key (repeatable)")->type_name("KEY=VALUE");
  sub->add_option("-o,--output", f->dir, "output directory (created if missing)")->required()->type_name("DIR");
  sub->add_option("--m0", f->options.m0, "kernel factor m0; 0: hydrostatic value");
  sub->add_option("--cells-per-radius", f->options.cells_per_radius, "grid cells per sphere radius");
  sub->add_option("--courant", f->options.courant, "Courant number, <= 1");
  sub->add_option("--height", f->options.height, "grid top (cm); 0: N d + 2 cm");
  sub->add_option("--dissipation-velocity", f->options.dissipation_velocity, "v_D (cm/s) of the smoothed switch (default 0.1)");
  return {sub, [f]() {
            dem::DemCase c = f->case_file.empty() ? dem::DemCase{} : dem::load_case(f->case_file);
            for (const auto& s : f->sets) dem::apply_setting(c, s);
            const bsr::CaseSetup setup = bsr::build(c, f->options);
            const std::filesystem::path dir(f->dir);
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (ec) throw IoError("cannot create output directory '" + f->dir + "': " + ec.message());
            check_writable((dir / "markers.dat").string(), "output directory");
            const bsr::RunResult r = bsr::run(setup.params, setup.initial, setup.options);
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

}  // namespace tapdyn::tools
