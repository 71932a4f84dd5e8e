// SPDX-License-Identifier: MIT
// tapdyn lyapunov: Lyapunov spectrum of a map (QR method) or of a flow (variational
// equations, Benettin QR at a fixed interval) with standard errors.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/pipeline/plots.hpp"
#include "tapdyn/pipeline/runs.hpp"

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
  flows::validate(o, flows::dimension(flow));
  auto ics = f.sys.initial_conditions();
  if (ics.empty()) ics.push_back(e.default_ic);
  for (const auto& ic : ics)
    if (static_cast<int>(ic.size()) != flows::dimension(flow))
      throw InvalidArgument("--ic has " + std::to_string(ic.size()) + " values; " + e.name + " needs " +
                            std::to_string(flows::dimension(flow)));
  cli::check_outputs(f.sys, {}, false);
  if (!f.sys.plot.empty()) throw InvalidArgument("--plot is not available for flows yet; use -o FILE");
  std::unique_ptr<AtomicFile> out;
  if (f.sys.output != "-") out = std::make_unique<AtomicFile>(f.sys.output);
  std::vector<flows::FlowLyapunovResult> results;
  for (const auto& ic : ics)
    results.push_back(flows::lyapunov(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), o));
  const int d = flows::dimension(flow);
  const int k = o.exponents == 0 ? d : o.exponents;
  std::string t;
  bool failed = false;
  const auto pad = [](std::string s, std::size_t w) {
    if (s.size() < w) s.insert(0, w - s.size(), ' ');
    return s;
  };
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    std::string ic;
    for (std::size_t j = 0; j < ics[i].size(); ++j) ic += (j ? ", " : "") + format_double(ics[i][j]);
    t += e.name + " from (" + ic + "): time " + format_double(o.time) + " after " + format_double(o.transient) +
         " transient, QR every " + format_double(o.interval) + ", " + std::to_string(o.blocks) + " blocks, " +
         std::string(flows::to_string(o.integrator.method)) + " rtol " + format_double(o.integrator.rtol) + " atol " +
         format_double(o.integrator.atol) + "\n";
    if (r.status != Status::ok) {
      t += "  status " + std::string(to_string(r.status)) + ": " + r.message + "\n";
      failed = true;
      continue;
    }
    t += "  i  " + pad("lambda_i (per unit time)", 26) + pad("stderr", 12) + "\n";
    for (int j = 0; j < r.exponents.size(); ++j) {
      char se[32];
      std::snprintf(se, sizeof se, "%.3g", r.standard_errors(j));
      t += "  " + std::to_string(j + 1) + "  " + pad(format_double(r.exponents(j)), 26) + pad(se, 12) + "\n";
    }
    if (k == d) {
      t += "  sum = " + format_double(r.exponents.sum());
      if (!e.divergence.empty())
        t += "   div f = " + e.divergence + " = " +
             format_double(flows::divergence(flow, Eigen::VectorXd::Zero(d), 0.0));
      t += "   Kaplan-Yorke dimension = " + format_double(analysis::kaplan_yorke_dimension(r.exponents)) + "\n";
    }
  }
  std::cout << t;
  if (out) {
    Provenance p{"lyapunov", cli::command_line(), {}, {}};
    p.add("system", e.name);
    for (const auto& a : flows::parameters(flow)) p.add(a.name, a.value);
    for (std::size_t i = 0; i < ics.size(); ++i) {
      std::string ic;
      for (double v : ics[i]) ic += (ic.empty() ? "" : ",") + format_double(v);
      p.add("ic " + std::to_string(i), ic);
      p.add("status " + std::to_string(i), std::string(to_string(results[i].status)) +
                                              (results[i].message.empty() ? "" : ": " + results[i].message));
    }
    p.add("time", o.time);
    p.add("transient", o.transient);
    p.add("interval", o.interval);
    p.add("blocks", static_cast<long long>(o.blocks));
    p.add("exponents", static_cast<long long>(k));
    p.add("stepper", std::string(flows::to_string(o.integrator.method)));
    p.add("rtol", o.integrator.rtol);
    p.add("atol", o.integrator.atol);
    p.add("initial_dt", o.integrator.initial_dt);
    p.add("max_dt", o.integrator.max_dt);
    p.note("method: variational equations with the flow, QR (Householder) every interval; Benettin et al., Meccanica 15, 9 (1980)");
    p.note("rows: one per initial condition whose run is ok; exponents per unit time; stderr over blocks");
    std::vector<std::string> cols{"ic"};
    for (int j = 1; j <= k; ++j) cols.push_back("lambda_" + std::to_string(j));
    for (int j = 1; j <= k; ++j) cols.push_back("stderr_" + std::to_string(j));
    std::string rows = table_header(p, cols);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      if (r.status != Status::ok) continue;
      rows += std::to_string(i);
      for (int j = 0; j < r.exponents.size(); ++j) rows += " " + format_double(r.exponents(j));
      for (int j = 0; j < r.standard_errors.size(); ++j) rows += " " + format_double(r.standard_errors(j));
      rows += "\n";
    }
    out->write(rows);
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
            const pipeline::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
            pipeline::validate(spec);
            cli::check_outputs(f->sys, {}, false);  // the picture comes from the run, not from -o
            const bool to_file = f->sys.output != "-";
            std::unique_ptr<AtomicFile> out;
            if (to_file) out = std::make_unique<AtomicFile>(f->sys.output);
            const auto results = pipeline::lyapunov_runs(spec, f->opt);
            std::cout << pipeline::lyapunov_report(spec, f->opt, results);
            bool failed = false;
            for (const auto& r : results) failed = failed || r.status != Status::ok;
            if (out) {
              pipeline::write_lyapunov_table(spec, f->opt, results, Provenance{"lyapunov", cli::command_line(), {}, {}}, *out);
              out->commit();
              cli::inform("lyapunov", "wrote " + f->sys.output);
            }
            if (!f->sys.plot.empty() && results.front().status == Status::ok) {
              const std::string tmp = f->sys.plot + ".convergence.tmp";
              {
                AtomicFile conv(tmp);
                pipeline::write_lyapunov_convergence(results.front(), f->opt, conv);
                conv.commit();
              }
              pipeline::plot_lyapunov_convergence(tmp, f->sys.plot, spec.system + ": convergence of the Lyapunov exponents",
                                                  static_cast<int>(results.front().exponents.size()));
              std::remove(tmp.c_str());
              cli::inform("lyapunov", "wrote " + f->sys.plot);
            }
            return failed ? cli::exit_failure : cli::exit_ok;
          }};
}

}  // namespace tapdyn::tools
