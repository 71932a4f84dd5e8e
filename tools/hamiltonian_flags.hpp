// SPDX-License-Identifier: MIT
#pragma once
// The flags `tapdyn hamiltonian` and `tapdyn invariants` share, bound to a RunConfig.
#include <memory>

#include "tapdyn/core/cli.hpp"
#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::tools {

struct HamiltonianFlags {
  hamiltonian::RunConfig run;
  cli::SystemFlags out;  // -o, --plot (system/--set/--ic are not used here)
};

inline void add_hamiltonian_flags(CLI::App& sub, HamiltonianFlags& f) {
  auto& c = f.run;
  sub.add_option("--system", c.system, "vortices, magnets or bec (default: the case file's, else vortices)");
  sub.add_option("--scheme", c.scheme, "integrator (default gauss4; the error message lists all for a system)");
  sub.add_option("--case", c.case_file, "TOML case file (data/cases/); explicit flags override it")->type_name("FILE.toml");
  sub.add_option("--config", c.config, "built-in initial data: ngon:N, random:N, collapse; magnets: line:N")
      ->type_name("SPEC");
  cli::bind_option(sub, "dt", c.integrate.dt, "time step");
  cli::bind_option(sub, "steps", c.integrate.steps, "number of steps");
  cli::bind_option(sub, "record_every", c.integrate.record_every, "record every this many steps");
  cli::bind_option(sub, "seed", c.seed, "seed of random:N");
  cli::bind_option(sub, "kirchhoff_units", c.kirchhoff_units, "vortices: interaction 1/(2 pi) (circulations) instead of 1");
  cli::bind_option(sub, "omega0", c.omega0, "bec: precession rate at the trap centre");
  cli::bind_option(sub, "radius", c.radius, "bec: Thomas-Fermi radius R");
  cli::bind_option(sub, "trap", c.trap, "magnets: harmonic trap coefficient (0: none)");
  cli::bind_option(sub, "space_dimension", c.space_dimension, "magnets: dimension n of space (1, 2, 3)");
}

/// Records which of --dt/--steps were given, so the case file fills only the others.
inline void note_given(const CLI::App& sub, HamiltonianFlags& f) {
  f.run.dt_given = sub.count("--dt") > 0;
  f.run.steps_given = sub.count("--steps") > 0;
}

}  // namespace tapdyn::tools
