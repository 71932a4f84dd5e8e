// SPDX-License-Identifier: MIT
#include "tapdyn/app/sweep_command.hpp"

#include <memory>

#include "tapdyn/app/distributed.hpp"
#include "tapdyn/app/flow_sweep.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app {

namespace {

/// The grid of the sweep from the flags (and for a catalogue system its name, overrides and ICs).
template <class Config>
void set_grid(Config& c, const SweepCommand& f) {
  if constexpr (requires { c.system; }) {
    c.system = f.sys.system;
    c.sets = f.sys.assignments();
    c.ics = f.sys.initial_conditions();
  }
  c.param = parse_param_range(f.param, "--param");
  c.shard = parse_shard(f.shard, "--shard");
  c.threads = f.sys.threads;
}

void report(const std::string& msg, const std::string& first_failure, const std::string& output) {
  cli::inform("sweep", first_failure.empty() ? msg : msg + " (first: " + first_failure + ")");
  if (!output.empty() && output != "-") cli::inform("sweep", "wrote " + output);
}

/// `--system dem-column`: the DEM column tap to tap over a case key (run_dem_sweep).
Status dem_sweep(const SweepCommand& f) {
  f.given.reject({"--ic", "--random-ics", "--seed", "--lyapunov", "--lyapunov-iterations", "--lyapunov-transient",
                  "--exponents", "--warm-start", "--descending", "--orbits", "--record", "--escape-radius", "--plane",
                  "--strobe", "--crossings", "--henon", "--plot-var"},
                 " does not apply to --system dem-column (use --case, --set KEY=VALUE, --taps, --transient, "
                 "--max-period, --period-tolerance)");
  if (f.case_file.empty()) throw InvalidArgument("--system dem-column needs --case FILE (a DEM case, units cm, g, s)");
  DemSweepConfig c = f.dem;
  c.base = dem::load_case(f.case_file);
  for (const auto& s : f.sys.sets) dem::apply_setting(c.base, s);
  set_grid(c, f);
  // --transient (the map sweeps' flag) counts taps here: left out of period detection and --plot.
  if (f.given.has("--transient")) c.transient = f.map.orbit.transient;
  if (f.given.has("--max-period")) c.period.max_period = f.map.orbit.max_period;
  if (f.given.has("--period-tolerance")) c.period.tolerance = f.map.orbit.period_tolerance;
  validate(c);
  // MPI (docs/scaling.md): as for map sweeps, workers compute and only rank 0 writes.
  const bool worker = distributed::is_worker();
  if (!worker) cli::check_outputs(f.sys);
  c.dist.resume = f.map.dist.resume;
  c.dist.checkpoint = distributed::checkpoint_dir(f.sys.output);
  AtomicFile out = worker ? AtomicFile(AtomicFile::Discard{}) : AtomicFile(f.sys.output);
  const auto summary =
      run_validated_dem_sweep(c, Provenance{"sweep", distributed::without_resume(cli::command_line()), {}, {}}, out);
  if (worker) return Status::ok;
  out.commit();
  distributed::remove_checkpoint(c.dist.checkpoint);
  if (distributed::last_stats().used) cli::inform("sweep", distributed::last_stats().summary());
  report(std::to_string(summary.values) + " values: " + std::to_string(summary.ok) + " ok, " +
             std::to_string(summary.failed) + " failed; " + std::to_string(summary.particle_steps) + " particle-steps",
         summary.first_failure, f.sys.output);
  if (!f.sys.plot.empty()) {
    plot_dem_sweep(f.sys.output, f.sys.plot, "DEM column (" + c.base.title + "): rise per tap", c.param.name,
                   c.transient);
    cli::inform("sweep", "wrote " + f.sys.plot);
  }
  return Status::ok;
}

/// A flow: section points versus the parameter (run_flow_sweep).
Status flow_sweep(const SweepCommand& f) {
  f.given.reject({"--record", "--random-ics", "--seed", "--lyapunov", "--lyapunov-iterations", "--lyapunov-transient",
                  "--exponents", "--warm-start", "--descending", "--orbits", "--max-period", "--period-tolerance",
                  "--escape-radius"},
                 " applies to map sweeps; " + f.sys.system +
                     " is a flow (use --crossings, --transient, --plane/--strobe, --time)");
  FlowSweepConfig c;
  set_grid(c, f);
  std::vector<Assignment> at_from = c.sets;
  at_from.push_back({c.param.name, c.param.from});
  const auto& e = flows::find_flow(c.system);
  bool known = false;
  for (const auto& p : e.parameters) known = known || p.name == c.param.name;
  if (!known) at_from.pop_back();  // validate() names the unknown parameter
  const auto flow = flows::make_flow(c.system, at_from);
  SectionSpec section = f.section;
  section.transient = f.given.has("--transient") ? f.map.orbit.transient : 100;
  c.section = section.request(flow, f.integrator.get(), f.given);
  validate(c);
  int var = e.variables.size() > 1 ? 1 : 0;
  if (c.section.plane) {
    // Default picture: the first variable not across the plane.
    int across = 0;
    c.section.plane->normal.cwiseAbs().maxCoeff(&across);
    var = across == 0 ? 1 : 0;
  }
  var = plot_variable(e, f.plot_var, var);
  cli::check_outputs(f.sys);
  AtomicFile out(f.sys.output);
  const auto summary = run_validated_flow_sweep(c, Provenance{"sweep", cli::command_line(), {}, {}}, out);
  out.commit();
  report(std::to_string(summary.orbits) + " orbits: " + std::to_string(summary.ok) + " ok, " +
             std::to_string(summary.short_of_crossings) + " short of crossings, " + std::to_string(summary.failed) +
             " failed",
         summary.first_failure, f.sys.output);
  if (!f.sys.plot.empty()) {
    plot_orbit_diagram(f.sys.output, f.sys.plot, e.name + " section points", c.param.name,
                       e.variables[static_cast<std::size_t>(var)], 6 + var, 0);
    cli::inform("sweep", "wrote " + f.sys.plot);
  }
  return Status::ok;
}

/// A map: the orbit diagram on the ordered engine, on threads or MPI ranks (run_sweep).
Status map_sweep(const SweepCommand& f) {
  f.given.reject({"--plane", "--strobe", "--direction", "--crossings", "--time", "--interior-samples", "--henon",
                  "--stepper", "--rtol", "--atol", "--initial-dt", "--max-dt"},
                 " applies to flows; " + f.sys.system + " is a map");
  SweepConfig c = f.map;
  set_grid(c, f);
  if (f.seed < 0) throw InvalidArgument("--seed = " + std::to_string(f.seed) + "; must be >= 0");
  c.seed = static_cast<unsigned long long>(f.seed);
  validate(c);
  const auto& entry = maps::find_map(c.system);
  const int var = plot_variable(entry, f.plot_var, entry.plot_variable);
  // MPI workers compute; only rank 0 writes (workers' files discard what they get).
  const bool worker = distributed::is_worker();
  if (!worker) cli::check_outputs(f.sys, {{f.orbits, "--orbits"}});
  c.dist.checkpoint = distributed::checkpoint_dir(f.sys.output);
  const auto open = [worker](const std::string& path) {
    return worker ? std::make_unique<AtomicFile>(AtomicFile::Discard{}) : std::make_unique<AtomicFile>(path);
  };
  const auto out = open(f.sys.output);
  const auto orbits = f.orbits.empty() ? nullptr : open(f.orbits);
  Provenance prov{"sweep", distributed::without_resume(cli::command_line()), {}, {}};
  const auto summary = run_validated_sweep(c, prov, *out, orbits.get(), true);
  if (worker) return Status::ok;
  out->commit();
  if (orbits) orbits->commit();
  distributed::remove_checkpoint(c.dist.checkpoint);
  if (distributed::last_stats().used) cli::inform("sweep", distributed::last_stats().summary());
  report(std::to_string(summary.orbits) + " orbits: " + std::to_string(summary.ok) + " ok, " +
             std::to_string(summary.escaped) + " escaped, " + std::to_string(summary.non_finite) + " non-finite",
         summary.first_failure, f.sys.output);
  if (!f.sys.plot.empty()) {
    const int d = static_cast<int>(entry.variables.size());
    plot_orbit_diagram(f.sys.output, f.sys.plot, entry.name + " orbit diagram", c.param.name,
                       entry.variables[static_cast<std::size_t>(var)], 4 + var, c.lyapunov ? d + 5 : 0);
    cli::inform("sweep", "wrote " + f.sys.plot);
  }
  return Status::ok;
}

}  // namespace

Status run_sweep_command(const SweepCommand& c) {
  if (c.sys.system == "dem-column") return dem_sweep(c);
  c.given.reject({"--case", "--taps"}, " applies to --system dem-column; " + c.sys.system + " is not the DEM column");
  if (flows::is_flow(c.sys.system)) return flow_sweep(c);
  return map_sweep(c);
}

}  // namespace tapdyn::app
