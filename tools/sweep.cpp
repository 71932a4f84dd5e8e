// SPDX-License-Identifier: MIT
// tapdyn sweep: orbit diagram of a map over one parameter.
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/dem_sweep.hpp"
#include "tapdyn/app/flow_sweep.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/app/sweep.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::tools {

namespace {
struct SweepFlags {
  cli::SystemFlags sys;
  app::SweepConfig config;
  std::string param, shard = "1/1", orbits, plot_var;
  long long seed = 1;
  IntegratorFlags integ;
  SectionFlags section;
  std::string case_file;
  app::DemSweepConfig dem;
};

/// `tapdyn sweep --system dem-column`: the DEM column tap to tap over a case key (lib/app dem_sweep).
int run_dem(SweepFlags& f, CLI::App& sub) {
  for (const char* flag : {"--ic", "--random-ics", "--seed", "--lyapunov", "--lyapunov-iterations", "--lyapunov-transient",
                           "--exponents", "--warm-start", "--descending", "--orbits", "--record", "--escape-radius",
                           "--plane", "--strobe", "--crossings", "--henon", "--plot-var"})
    if (sub.get_option(flag)->count() > 0)
      throw InvalidArgument(std::string(flag) + " does not apply to --system dem-column (use --case, --set KEY=VALUE, "
                            "--taps, --transient, --max-period, --period-tolerance)");
  if (f.case_file.empty()) throw InvalidArgument("--system dem-column needs --case FILE (a DEM case, units cm, g, s)");
  app::DemSweepConfig& c = f.dem;
  c.base = dem::load_case(f.case_file);
  for (const auto& s : f.sys.sets) dem::apply_setting(c.base, s);
  c.param = parse_param_range(f.param, "--param");
  c.shard = parse_shard(f.shard, "--shard");
  c.threads = f.sys.threads;
  // --transient (the map sweeps' flag) counts taps here: left out of period detection and --plot.
  if (sub.get_option("--transient")->count() > 0) c.transient = f.config.orbit.transient;
  if (sub.get_option("--max-period")->count() > 0) c.period.max_period = f.config.orbit.max_period;
  if (sub.get_option("--period-tolerance")->count() > 0) c.period.tolerance = f.config.orbit.period_tolerance;
  app::validate(c);
  cli::check_outputs(f.sys);
  AtomicFile out(f.sys.output);
  const auto summary = app::run_dem_sweep(c, Provenance{"sweep", cli::command_line(), {}, {}}, out);
  out.commit();
  std::string msg = std::to_string(summary.values) + " values: " + std::to_string(summary.ok) + " ok, " +
                    std::to_string(summary.failed) + " failed; " + std::to_string(summary.particle_steps) +
                    " particle-steps";
  if (!summary.first_failure.empty()) msg += " (first: " + summary.first_failure + ")";
  cli::inform("sweep", msg);
  if (f.sys.output != "-") cli::inform("sweep", "wrote " + f.sys.output);
  if (!f.sys.plot.empty()) {
    app::plot_dem_sweep(f.sys.output, f.sys.plot, "DEM column (" + c.base.title + "): rise per tap",
                             c.param.name, c.transient);
    cli::inform("sweep", "wrote " + f.sys.plot);
  }
  return cli::exit_ok;
}

/// `tapdyn sweep` on a flow: section points versus the parameter (lib/app flow_sweep).
int run_flow(SweepFlags& f, CLI::App& sub) {
  for (const char* flag : {"--record", "--random-ics", "--seed", "--lyapunov", "--lyapunov-iterations",
                           "--lyapunov-transient", "--exponents", "--warm-start", "--descending", "--orbits",
                           "--max-period", "--period-tolerance", "--escape-radius"})
    if (sub.get_option(flag)->count() > 0)
      throw InvalidArgument(std::string(flag) + " applies to map sweeps; " + f.sys.system +
                            " is a flow (use --crossings, --transient, --plane/--strobe, --time)");
  app::FlowSweepConfig c;
  c.system = f.sys.system;
  c.sets = f.sys.assignments();
  c.ics = f.sys.initial_conditions();
  c.param = parse_param_range(f.param, "--param");
  c.shard = parse_shard(f.shard, "--shard");
  c.threads = f.sys.threads;
  std::vector<Assignment> at_from = c.sets;
  at_from.push_back({c.param.name, c.param.from});
  const auto& e = flows::find_flow(c.system);
  bool known = false;
  for (const auto& p : e.parameters) known = known || p.name == c.param.name;
  if (!known) at_from.pop_back();  // validate() names the unknown parameter
  const auto flow = flows::make_flow(c.system, at_from);
  f.section.transient = sub.get_option("--transient")->count() > 0 ? f.config.orbit.transient : 100;
  c.section = f.section.request(flow, f.integ.get());
  app::validate(c);
  int var = e.variables.size() > 1 ? 1 : 0;
  if (c.section.plane) {
    // Default picture: the first variable not across the plane.
    int across = 0;
    c.section.plane->normal.cwiseAbs().maxCoeff(&across);
    var = across == 0 ? 1 : 0;
  }
  if (!f.plot_var.empty()) {
    var = -1;
    for (std::size_t i = 0; i < e.variables.size(); ++i)
      if (e.variables[i] == f.plot_var) var = static_cast<int>(i);
    if (var < 0) throw InvalidArgument("--plot-var '" + f.plot_var + "' is not a variable of " + e.name);
  }
  cli::check_outputs(f.sys);
  AtomicFile out(f.sys.output);
  const auto summary = app::run_flow_sweep(c, Provenance{"sweep", cli::command_line(), {}, {}}, out);
  out.commit();
  std::string msg = std::to_string(summary.orbits) + " orbits: " + std::to_string(summary.ok) + " ok, " +
                    std::to_string(summary.short_of_crossings) + " short of crossings, " + std::to_string(summary.failed) +
                    " failed";
  if (!summary.first_failure.empty()) msg += " (first: " + summary.first_failure + ")";
  cli::inform("sweep", msg);
  if (f.sys.output != "-") cli::inform("sweep", "wrote " + f.sys.output);
  if (!f.sys.plot.empty()) {
    app::plot_orbit_diagram(f.sys.output, f.sys.plot, e.name + " section points", c.param.name,
                                 e.variables[static_cast<std::size_t>(var)], 6 + var, 0);
    cli::inform("sweep", "wrote " + f.sys.plot);
  }
  return cli::exit_ok;
}
}  // namespace

cli::Subcommand add_sweep(CLI::App& app) {
  auto f = std::make_shared<SweepFlags>();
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
  cli::bind_fields(*sub, f->config.orbit);
  cli::bind_option(*sub, "random_ics", f->config.random_ics, "extra random initial conditions per value (catalogue box)");
  cli::bind_option(*sub, "seed", f->seed, "seed of the random initial conditions");
  sub->add_flag("--lyapunov", f->config.lyapunov, "add the leading Lyapunov exponent(s) (see --exponents) and standard errors");
  cli::bind_option(*sub, "lyapunov_iterations", f->config.lyap.iterations, "iterations of the exponent, from the orbit's end");
  cli::bind_option(*sub, "lyapunov_transient", f->config.lyap.transient, "tangent-vector alignment before averaging");
  cli::bind_option(*sub, "exponents", f->config.lyap.exponents, "number of exponents with --lyapunov (0: all)");
  sub->add_flag("--warm-start", f->config.warm_start,
                "start each value from the previous value's final state (hysteresis)");
  sub->add_flag("--descending", f->config.descending, "visit the grid from TO down to FROM");
  sub->add_option("--shard", f->shard, "compute only slice K of N (job arrays; join with 'tapdyn merge')")
      ->type_name("K/N")->default_str("1/1");
  sub->add_flag("--resume", f->config.dist.resume,
                "complete an interrupted MPI (or --resume) run from its checkpoint OUTPUT.chunks (docs/scaling.md)");
  sub->add_option("--orbits", f->orbits, "also write the per-orbit table (status, period, iterations)")
      ->type_name("FILE")
      ->check(cli::file_name_check());
  sub->add_option("--plot-var", f->plot_var, "variable drawn by --plot (default: the system's usual one)");
  sub->add_option("--case", f->case_file, "--system dem-column: the DEM case file (TOML; units cm, g, s; "
                  "--set KEY=VALUE overrides its keys, --param sweeps a real-valued key)")->type_name("FILE");
  sub->add_option("--taps", f->dem.taps, "--system dem-column: taps per value")->default_val(200);
  f->section.add(*sub, 100);
  f->integ.add(*sub);
  cli::add_output_flags(*sub, f->sys, "points file");
  cli::add_thread_flag(*sub, f->sys);
  return {sub, [f, sub]() {
            if (f->sys.system == "dem-column") return run_dem(*f, *sub);
            for (const char* flag : {"--case", "--taps"})
              if (sub->get_option(flag)->count() > 0)
                throw InvalidArgument(std::string(flag) + " applies to --system dem-column; " + f->sys.system +
                                      " is not the DEM column");
            if (flows::is_flow(f->sys.system)) return run_flow(*f, *sub);
            for (const char* flag : {"--plane", "--strobe", "--direction", "--crossings", "--time", "--interior-samples", "--henon",
                                     "--stepper", "--rtol", "--atol", "--initial-dt", "--max-dt"})
              if (sub->get_option(flag)->count() > 0)
                throw InvalidArgument(std::string(flag) + " applies to flows; " + f->sys.system + " is a map");
            app::SweepConfig& c = f->config;
            c.system = f->sys.system;
            c.sets = f->sys.assignments();
            c.ics = f->sys.initial_conditions();
            c.param = parse_param_range(f->param, "--param");
            c.shard = parse_shard(f->shard, "--shard");
            c.threads = f->sys.threads;
            if (f->seed < 0) throw InvalidArgument("--seed = " + std::to_string(f->seed) + "; must be >= 0");
            c.seed = static_cast<unsigned long long>(f->seed);
            app::validate(c);
            const auto& entry = maps::find_map(c.system);
            int var = entry.plot_variable;
            if (!f->plot_var.empty()) {
              var = -1;
              for (std::size_t i = 0; i < entry.variables.size(); ++i)
                if (entry.variables[i] == f->plot_var) var = static_cast<int>(i);
              if (var < 0) throw InvalidArgument("--plot-var '" + f->plot_var + "' is not a variable of " + entry.name);
            }
            namespace dist = app::distributed;
            // MPI workers compute; only rank 0 writes (workers' files discard what they get).
            const bool worker = dist::is_worker();
            if (!worker) cli::check_outputs(f->sys, {{f->orbits, "--orbits"}});
            c.dist.checkpoint = dist::checkpoint_dir(f->sys.output);
            AtomicFile out = worker ? AtomicFile(AtomicFile::Discard{}) : AtomicFile(f->sys.output);
            std::unique_ptr<AtomicFile> orbits;
            if (!f->orbits.empty()) orbits = (worker ? std::make_unique<AtomicFile>(AtomicFile::Discard{}) : std::make_unique<AtomicFile>(f->orbits));
            Provenance prov{"sweep", dist::without_resume(cli::command_line()), {}, {}};
            const auto summary = app::run_sweep(c, prov, out, orbits.get(), true);
            if (worker) return cli::exit_ok;
            out.commit();
            if (orbits) orbits->commit();
            dist::remove_checkpoint(c.dist.checkpoint);
            if (dist::last_stats().used) cli::inform("sweep", dist::last_stats().summary());
            std::string msg = std::to_string(summary.orbits) + " orbits: " + std::to_string(summary.ok) + " ok, " +
                              std::to_string(summary.escaped) + " escaped, " + std::to_string(summary.non_finite) +
                              " non-finite";
            if (!summary.first_failure.empty()) msg += " (first: " + summary.first_failure + ")";
            cli::inform("sweep", msg);
            if (!f->sys.output.empty() && f->sys.output != "-") cli::inform("sweep", "wrote " + f->sys.output);
            if (!f->sys.plot.empty()) {
              const int d = static_cast<int>(entry.variables.size());
              app::plot_orbit_diagram(f->sys.output, f->sys.plot,
                                           entry.name + " orbit diagram", c.param.name,
                                           entry.variables[static_cast<std::size_t>(var)], 4 + var,
                                           c.lyapunov ? d + 5 : 0);
              cli::inform("sweep", "wrote " + f->sys.plot);
            }
            return cli::exit_ok;
          }};
}

const Registration register_sweep{"sweep", 30, add_sweep};

}  // namespace tapdyn::tools
