// SPDX-License-Identifier: MIT
// tapdyn hamiltonian: integrate point vortices, point magnets or BEC vortices; write the
// trajectory and the invariants.
#include <memory>

#include "hamiltonian_flags.hpp"
#include "report.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/hamiltonian.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::tools {

cli::Subcommand add_hamiltonian(CLI::App& app) {
  struct Flags : HamiltonianFlags {
    double max_drift = 1e-3;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("hamiltonian", "Integrate a Hamiltonian particle system with a structure-preserving scheme");
  sub->footer("Example: tapdyn hamiltonian --system vortices --scheme gauss4 --config collapse --dt 1e-3 --steps 1000 -o run.tsv\n"
              "Writes t, H, the impulses and the state every --record-every steps. Exit 1 if the run fails\n"
              "(coincident particles, a solver that does not converge); the file then holds the steps before it.\n" + scheme_help());
  add_hamiltonian_flags(*sub, *f);
  cli::bind_option(*sub, "max_drift", f->max_drift,
                   "largest relative error of a conserved invariant (H, impulses) for status ok; beyond it the run "
                   "reports the drift and exits 1 (the trajectory is still written)");
  cli::add_output_flags(*sub, f->out, "trajectory file");
  return {sub, [f, sub]() {
            note_given(*sub, *f);
            if (!(f->max_drift > 0.0)) throw InvalidArgument("--max-drift = " + format_double(f->max_drift) + "; must be > 0");
            const auto config = hamiltonian::resolve(f->run);
            cli::check_outputs(f->out, {}, true, {{f->run.case_file, "--case"}});
            const auto report =
                app::run_hamiltonian({config, f->out.output, f->out.plot, cli::command_line(), f->max_drift});
            return finish("hamiltonian", report);
          }};
}

const Registration register_hamiltonian{"hamiltonian", 120, add_hamiltonian};

}  // namespace tapdyn::tools
