// SPDX-License-Identifier: MIT
// tapdyn lyapunov: Lyapunov spectrum of a map (QR method) or of a flow (variational
// equations, Benettin QR at a fixed interval) with standard errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/app/flow_runs.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/app/runs.hpp"

namespace tapdyn::tools {

namespace {

template <class Flags>
int run_flow_lyapunov(Flags& f, CLI::App& sub) {
  if (sub.get_option("--iterations")->count() > 0)
    throw InvalidArgument("--iterations applies to maps; " + f.sys.system + " is a flow (use --time)");
  const auto flow = flows::make_flow(f.sys.system, f.sys.assignments());
  const auto& e = flows::info(flow);
  flows::FlowLyapunovOptions o;
  o.integrator = f.integ.get();
  o.time = f.time;
  o.interval = f.interval;
  if (sub.get_option("--transient")->count() > 0) o.transient = static_cast<double>(f.opt.transient);
  o.exponents = f.opt.exponents;
  o.blocks = f.opt.blocks;
  o.escape_radius = f.opt.escape_radius;
  if (!(o.time > 0.0) || !std::isfinite(o.time))
    throw InvalidArgument("--time = " + format_double(o.time) + "; must be finite and > 0");
  if (!(o.interval > 0.0) || o.interval > o.time)
    throw InvalidArgument("--interval = " + format_double(o.interval) + "; must be in (0, --time]");
  if (o.time / o.interval < static_cast<double>(o.blocks))
    throw InvalidArgument("--interval = " + format_double(o.interval) + " with --time = " + format_double(o.time) +
                          " gives fewer QR intervals than --blocks (" + std::to_string(o.blocks) +
                          "); must be <= " + format_double(o.time / o.blocks));
  if (o.time / o.interval > 1e9 || o.transient / o.interval > 1e9)
    throw InvalidArgument("--interval = " + format_double(o.interval) + " needs more than 1e9 QR intervals for --time and "
                          "--transient; must be >= " + format_double(std::max(o.time, o.transient) / 1e9));
  flows::validate(o, flows::dimension(flow));
  auto ics = f.sys.initial_conditions();
  if (ics.empty()) ics.push_back(e.default_ic);
  for (const auto& ic : ics) e.check_ic(ic, "--ic");
  cli::check_outputs(f.sys, {}, false);
  if (!f.sys.plot.empty()) throw InvalidArgument("--plot is not available for flows yet; use -o FILE");
  std::unique_ptr<AtomicFile> out;
  if (f.sys.output != "-") out = std::make_unique<AtomicFile>(f.sys.output);
  std::vector<flows::FlowLyapunovResult> results;
  for (const auto& ic : ics)
    results.push_back(flows::lyapunov(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), o));
  std::cout << app::flow_lyapunov_report(flow, ics, o, results);
  bool failed = false;
  for (const auto& r : results) failed = failed || r.status != Status::ok;
  if (out) {
    app::write_flow_lyapunov_table(flow, ics, o, results, Provenance{"lyapunov", cli::command_line(), {}, {}}, *out);
    out->commit();
    cli::inform("lyapunov", "wrote " + f.sys.output);
  }
  return failed ? cli::exit_failure : cli::exit_ok;
}

}  // namespace

cli::Subcommand add_lyapunov(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    analysis::LyapunovOptions opt;
    IntegratorFlags integ;
    double time = 1e4, interval = 1.0;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("lyapunov", "Lyapunov spectrum of a map or a flow by QR re-orthonormalisation");
  sub->footer("Example: tapdyn lyapunov --system henon --iterations 1e6\n"
              "         tapdyn lyapunov --system lorenz --time 2e4 --interval 0.5 --transient 50\n"
              "Flows: variational equations integrated with the flow, QR every --interval; exponents per unit time;\n"
              "--transient is then a time (integer time units, default 100), --iterations does not apply.\n"
              "Prints a table; -o FILE also writes one row per initial condition: ic, lambda_1..k, stderr_1..k.\n"
              "--plot draws the convergence of the first initial condition's run.\n"
              "Exponents are per iteration (natural log). Exit 1 if an orbit escapes or becomes non-finite.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_fields(*sub, f->opt);
  auto* time_opt = sub->add_option("--time", f->time, "flows: averaging time (time units)")->default_str("1e4");
  auto* interval_opt =
      sub->add_option("--interval", f->interval, "flows: time between QR re-orthonormalisations (time units)")->default_str("1");
  f->integ.add(*sub);
  cli::add_output_flags(*sub, f->sys, "data file (default '-': only the table, on stdout)");
  return {sub, [f, sub, time_opt, interval_opt]() {
            if (flows::is_flow(f->sys.system)) return run_flow_lyapunov(*f, *sub);
            for (const char* flag : {"--stepper", "--rtol", "--atol", "--initial-dt", "--max-dt"})
              if (sub->get_option(flag)->count() > 0)
                throw InvalidArgument(std::string(flag) + " applies to flows; " + f->sys.system + " is a map");
            if (time_opt->count() > 0 || interval_opt->count() > 0)
              throw InvalidArgument("--time and --interval apply to flows; " + f->sys.system + " is a map (use --iterations)");
            const app::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
            app::validate(spec);
            cli::check_outputs(f->sys, {}, false);  // the picture comes from the run, not from -o
            const bool to_file = f->sys.output != "-";
            std::unique_ptr<AtomicFile> out;
            if (to_file) out = std::make_unique<AtomicFile>(f->sys.output);
            const auto results = app::lyapunov_runs(spec, f->opt);
            std::cout << app::lyapunov_report(spec, f->opt, results);
            bool failed = false;
            for (const auto& r : results) failed = failed || r.status != Status::ok;
            if (out) {
              app::write_lyapunov_table(spec, f->opt, results, Provenance{"lyapunov", cli::command_line(), {}, {}}, *out);
              out->commit();
              cli::inform("lyapunov", "wrote " + f->sys.output);
            }
            if (!f->sys.plot.empty() && results.front().status == Status::ok) {
              const std::string tmp = f->sys.plot + ".convergence.tmp";
              {
                AtomicFile conv(tmp);
                app::write_lyapunov_convergence(results.front(), f->opt, conv);
                conv.commit();
              }
              app::plot_lyapunov_convergence(tmp, f->sys.plot, spec.system + ": convergence of the Lyapunov exponents",
                                                  static_cast<int>(results.front().exponents.size()));
              std::remove(tmp.c_str());
              cli::inform("lyapunov", "wrote " + f->sys.plot);
            }
            return failed ? cli::exit_failure : cli::exit_ok;
          }};
}

const Registration register_lyapunov{"lyapunov", 40, add_lyapunov};

}  // namespace tapdyn::tools
