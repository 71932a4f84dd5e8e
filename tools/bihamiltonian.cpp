// SPDX-License-Identifier: MIT
// tapdyn bihamiltonian: Poisson, compatibility, Lenard–Magri, involution and conservation checks.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::tools {

cli::Subcommand add_bihamiltonian(CLI::App& app) {
  struct Flags {
    std::string system = "toda";
    bihamiltonian::SystemParameters params{.n = 0};
    bihamiltonian::CheckOptions options;
    double quadratic_half = 0.5;
    bool no_trajectory = false;
    long long seed = 1;
    std::string output;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("bihamiltonian",
                                 "Poisson-structure checks: skew, Jacobi, compatibility, Lenard-Magri, involution, conservation");
  std::string systems = "Systems (all dimensionless unless stated):\n";
  for (const auto& e : bihamiltonian::catalogue()) systems += "  " + e.name + ": " + e.help + "\n";
  sub->footer("Example: tapdyn bihamiltonian --system toda --n 6 --samples 20 -o toda.tsv\n" + systems +
              "Prints check, subject, residual, tolerance, verdict (PASS/FAIL; INFO = reported, not checked). Residuals are\n"
              "scaled to the sum of the absolute values of their terms; conservation drifts are relative, along a\n"
              "Gauss-Legendre (order 6) trajectory. Exit 0 if every check passes, 1 if any fails, 2 for bad input.\n"
              "Theory and findings: docs/bihamiltonian.md.");
  sub->add_option("--system", f->system, "system to check (default toda; see the list below)");
  cli::bind_option(*sub, "n", f->params.n, "size: sites / particles / grid points (0: the system's default)");
  cli::bind_option(*sub, "samples", f->options.samples, "sampled phase-space points for the algebraic checks");
  cli::bind_option(*sub, "seed", f->seed, "seed of the sample points (point s uses seed + s)");
  cli::bind_option(*sub, "coupling", f->params.coupling, "calogero-moser: coupling g (dimensionless)");
  cli::bind_option(*sub, "trap", f->params.trap, "magnets: harmonic trap coefficient (0: none)");
  cli::bind_option(*sub, "length", f->params.length, "kdv: period L of the grid (x units)");
  cli::bind_option(*sub, "speed", f->params.speed, "kdv: soliton speed c of the trajectory's initial data (x units per time unit)");
  cli::bind_option(*sub, "cells_per_sphere", f->params.cells_per_sphere, "bsr-elastic: cells per sphere q");
  cli::bind_option(*sub, "compression", f->params.compression, "bsr-elastic: relative compression of the ring (ring length N d (1 - c))");
  cli::bind_option(*sub, "amplitude", f->params.amplitude,
                   "bsr-elastic: velocity amplitude in units of the contact-opening threshold (< 1: contacts stay closed)");
  cli::bind_option(*sub, "quadratic_half", f->quadratic_half,
                   "toda: coefficient of {a_i, a_(i+1)} in the quadratic bracket (1/2; other values are a negative control)");
  cli::bind_option(*sub, "no_trajectory", f->no_trajectory, "skip the conservation check");
  sub->add_option("-o,--output", f->output, "also write the table as a data file with provenance")->type_name("FILE");
  return {sub, [f]() {
            if (f->seed < 0) throw InvalidArgument("--seed = " + std::to_string(f->seed) + "; must be >= 0");
            if (f->params.n < 0) throw InvalidArgument("--n = " + std::to_string(f->params.n) + "; must be >= 0 (0: the system's default)");
            f->options.seed = static_cast<std::uint64_t>(f->seed);
            f->options.trajectory = !f->no_trajectory;
            bihamiltonian::validate(f->options);
            if (f->quadratic_half != 0.5 && f->system != "toda")
              throw InvalidArgument("--quadratic-half applies to --system toda only, not '" + f->system + "'");
            const auto system = f->system == "toda" ? bihamiltonian::toda(f->params.n > 0 ? f->params.n : 6, f->quadratic_half)
                                                    : bihamiltonian::make_system(f->system, f->params);
            if (!f->output.empty()) check_writable(f->output, "output file");
            const auto report = bihamiltonian::run_checks(system, f->options);
            std::cout << bihamiltonian::format_report(report);
            if (!f->output.empty()) {
              Provenance p{"bihamiltonian", cli::command_line(), {}, {}};
              bihamiltonian::describe(system, f->options, report, p);
              write_table(f->output, p, bihamiltonian::report_columns(), bihamiltonian::report_body(report));
              cli::inform("bihamiltonian", "wrote " + f->output);
            }
            if (report.status != Status::ok) cli::inform("bihamiltonian", report.message);
            return report.status == Status::ok && report.failures == 0 ? cli::exit_ok : cli::exit_failure;
          }};
}

const Registration register_bihamiltonian{"bihamiltonian", 160, add_bihamiltonian};

}  // namespace tapdyn::tools
