// SPDX-License-Identifier: MIT
// tapdyn sweep: orbit diagram of a map, a flow's section points or the DEM column's taps over
// one parameter. Binds the flags; the backend is app::run_sweep_command.
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/sweep_command.hpp"

namespace tapdyn::tools {

cli::Subcommand add_sweep(CLI::App& app) {
  auto f = std::make_shared<app::SweepCommand>();
  auto* sub = app.add_subcommand("sweep", "orbit diagram: recorded points of each orbit over a parameter grid");
  sub->footer(
      "Example: tapdyn sweep --system com-map --param gamma=0:20:2000 --lyapunov -o sweep.dat --plot sweep.png\n"
      "Rows: one per recorded point of each orbit whose status is ok; --orbits lists every orbit's status.\n"
      "Flows: tapdyn sweep --system rossler --param c=2:6:200 --plane x=0 --direction - --crossings 50 -o r.dat\n"
      "  rows: PARAM ic crossing t direction <variables>, every crossing after --transient (default 100 crossings);\n"
      "  each orbit starts from its --ic at t = 0; the header counts orbits short of crossings within --time.\n"
      "DEM column: tapdyn sweep --system dem-column --case data/cases/fig5.toml --param amplitude=0.1:0.6:51 -o d.dat --plot d.png\n"
      "  rows: PARAM status period, then taps.dat's section columns for every tap; amplitude in cm (case units).");
  cli::add_system_flags(*sub, f->sys);
  sub->add_option("--param", f->param, "swept parameter and grid NAME=FROM:TO:COUNT[:log]")
      ->required()->type_name("NAME=FROM:TO:COUNT");
  cli::bind_fields(*sub, f->map.orbit);
  cli::bind_option(*sub, "random_ics", f->map.random_ics, "extra random initial conditions per value (catalogue box)");
  cli::bind_option(*sub, "seed", f->seed, "seed of the random initial conditions");
  sub->add_flag("--lyapunov", f->map.lyapunov, "add the leading Lyapunov exponent(s) (see --exponents) and standard errors");
  cli::bind_option(*sub, "lyapunov_iterations", f->map.lyap.iterations, "iterations of the exponent, from the orbit's end");
  cli::bind_option(*sub, "lyapunov_transient", f->map.lyap.transient, "tangent-vector alignment before averaging");
  cli::bind_option(*sub, "exponents", f->map.lyap.exponents, "number of exponents with --lyapunov (0: all)");
  sub->add_flag("--warm-start", f->map.warm_start,
                "start each value from the previous value's final state (hysteresis)");
  sub->add_flag("--descending", f->map.descending, "visit the grid from TO down to FROM");
  sub->add_option("--shard", f->shard, "compute only slice K of N (job arrays; join with 'tapdyn merge')")
      ->type_name("K/N")->default_str("1/1");
  sub->add_flag("--resume", f->map.dist.resume,
                "complete an interrupted MPI (or --resume) run from its checkpoint OUTPUT.chunks (docs/scaling.md)");
  sub->add_option("--orbits", f->orbits, "also write the per-orbit table (status, period, iterations)")
      ->type_name("FILE")
      ->check(cli::file_name_check());
  sub->add_option("--plot-var", f->plot_var, "variable drawn by --plot (default: the system's usual one)");
  sub->add_option("--case", f->case_file, "--system dem-column: the DEM case file (TOML; units cm, g, s; "
                  "--set KEY=VALUE overrides its keys, --param sweeps a real-valued key)")->type_name("FILE");
  sub->add_option("--taps", f->dem.taps, "--system dem-column: taps per value")->default_val(200);
  add_section_flags(*sub, f->section, 100);
  add_integrator_flags(*sub, f->integrator);
  cli::add_output_flags(*sub, f->sys, "points file");
  cli::add_thread_flag(*sub, f->sys);
  return with_backend(sub, f, &app::run_sweep_command);
}

const Registration register_sweep{"sweep", 30, add_sweep};

}  // namespace tapdyn::tools
