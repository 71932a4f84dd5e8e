// SPDX-License-Identifier: MIT
// tapdyn invariants: integrate over [0, 10T] and check the conserved quantities.
#include <memory>

#include "hamiltonian_flags.hpp"
#include "report.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/hamiltonian.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::tools {

cli::Subcommand add_invariants(CLI::App& app) {
  struct Flags {
    HamiltonianFlags h;
    double tolerance = 1e-6;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("invariants", "Invariant-conservation check: relative errors of H and the impulses over [0, 10T]");
  sub->footer("Example: tapdyn invariants --system vortices --scheme pair-yoshida4 --config random:5 --dt 1e-2 --steps 1e3 --tolerance 1e-6\n"
              "T = steps * dt; the run covers 10T. Prints max |dH/H| on [0, T] and [0, 10T], the secular slope, the\n"
              "impulse errors and PASS or FAIL; exit 1 on FAIL. -o writes the error time series.\n" + scheme_help());
  add_hamiltonian_flags(*sub, f->h);
  cli::bind_option(*sub, "tolerance", f->tolerance, "largest relative error of a conserved invariant for PASS");
  cli::add_output_flags(*sub, f->h.out, "error time-series file");
  return {sub, [f, sub]() {
            note_given(*sub, f->h);
            if (!(f->tolerance > 0.0)) throw InvalidArgument("--tolerance = " + format_double(f->tolerance) + "; must be > 0");
            auto config = hamiltonian::resolve(f->h.run);
            if (config.integrate.steps > (1LL << 40)) throw InvalidArgument("--steps too large for a 10T run");
            config.integrate.steps *= 10;
            cli::check_outputs(f->h.out, {}, true, {{f->h.run.case_file, "--case"}});
            const auto report = app::run_invariants({config, f->h.out.output, f->h.out.plot, cli::command_line()}, f->tolerance);
            return finish("invariants", report);
          }};
}

const Registration register_invariants{"invariants", 130, add_invariants};

}  // namespace tapdyn::tools
