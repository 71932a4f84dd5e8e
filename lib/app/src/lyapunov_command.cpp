// SPDX-License-Identifier: MIT
#include "tapdyn/app/lyapunov_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "tapdyn/app/flow_runs.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/app/runs.hpp"
#include "tapdyn/core/error.hpp"

namespace tapdyn::app {

namespace {

template <class R>
Status all_ok(const std::vector<R>& results) {
  for (const auto& r : results)
    if (r.status != Status::ok) return r.status;
  return Status::ok;
}

/// A flow: variational equations with the flow, QR every --interval (flows::lyapunov).
Status flow_lyapunov(const LyapunovCommand& f) {
  f.given.reject({"--iterations"}, " applies to maps; " + f.sys.system + " is a flow (use --time)");
  const auto flow = flows::make_flow(f.sys.system, f.sys.assignments());
  const auto& e = flows::info(flow);
  flows::FlowLyapunovOptions o;
  o.integrator = f.integrator.get();
  o.time = f.time;
  o.interval = f.interval;
  if (f.given.has("--transient")) o.transient = static_cast<double>(f.opt.transient);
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
  const auto ics = checked_ics(e, f.sys.initial_conditions());
  cli::check_outputs(f.sys, {}, false);
  if (!f.sys.plot.empty()) throw InvalidArgument("--plot is not available for flows yet; use -o FILE");
  std::unique_ptr<AtomicFile> out;
  if (f.sys.output != "-") out = std::make_unique<AtomicFile>(f.sys.output);
  std::vector<flows::FlowLyapunovResult> results;
  for (const auto& ic : ics)
    results.push_back(
        flows::lyapunov(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), o));
  std::cout << flow_lyapunov_report(flow, ics, o, results);
  if (out) {
    write_flow_lyapunov_table(flow, ics, o, results, Provenance{"lyapunov", cli::command_line(), {}, {}}, *out);
    out->commit();
    cli::inform("lyapunov", "wrote " + f.sys.output);
  }
  return all_ok(results);
}

/// A map: the QR method along each orbit (lyapunov_runs), and the convergence picture.
Status map_lyapunov(const LyapunovCommand& f) {
  f.given.reject({"--stepper", "--rtol", "--atol", "--initial-dt", "--max-dt"},
                 " applies to flows; " + f.sys.system + " is a map");
  if (f.given.has("--time") || f.given.has("--interval"))
    throw InvalidArgument("--time and --interval apply to flows; " + f.sys.system + " is a map (use --iterations)");
  const RunSpec spec{f.sys.system, f.sys.assignments(), f.sys.initial_conditions()};
  validate(spec);
  cli::check_outputs(f.sys, {}, false);  // the picture comes from the run, not from -o
  std::unique_ptr<AtomicFile> out;
  if (f.sys.output != "-") out = std::make_unique<AtomicFile>(f.sys.output);
  const auto results = lyapunov_runs(spec, f.opt);
  std::cout << lyapunov_report(spec, f.opt, results);
  if (out) {
    write_lyapunov_table(spec, f.opt, results, Provenance{"lyapunov", cli::command_line(), {}, {}}, *out);
    out->commit();
    cli::inform("lyapunov", "wrote " + f.sys.output);
  }
  if (!f.sys.plot.empty() && results.front().status == Status::ok) {
    const std::string tmp = f.sys.plot + ".convergence.tmp";
    {
      AtomicFile conv(tmp);
      write_lyapunov_convergence(results.front(), f.opt, conv);
      conv.commit();
    }
    plot_lyapunov_convergence(tmp, f.sys.plot, spec.system + ": convergence of the Lyapunov exponents",
                              static_cast<int>(results.front().exponents.size()));
    std::remove(tmp.c_str());
    cli::inform("lyapunov", "wrote " + f.sys.plot);
  }
  return all_ok(results);
}

}  // namespace

Status run_lyapunov_command(const LyapunovCommand& c) {
  return flows::is_flow(c.sys.system) ? flow_lyapunov(c) : map_lyapunov(c);
}

}  // namespace tapdyn::app
