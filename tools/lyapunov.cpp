// SPDX-License-Identifier: MIT
// tapdyn lyapunov: Lyapunov spectrum of a map (QR method) with standard errors.
#include <cstdio>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/pipeline/plots.hpp"
#include "tapdyn/pipeline/runs.hpp"

namespace tapdyn::tools {

cli::Subcommand add_lyapunov(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    analysis::LyapunovOptions opt;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("lyapunov", "Lyapunov spectrum of a map by QR re-orthonormalisation");
  sub->footer("Example: tapdyn lyapunov --system henon --iterations 1e6\n"
              "Prints a table; -o FILE also writes one row per initial condition: ic, lambda_1..k, stderr_1..k.\n"
              "--plot draws the convergence of the first initial condition's run.\n"
              "Exponents are per iteration (natural log). Exit 1 if an orbit escapes or becomes non-finite.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_fields(*sub, f->opt);
  cli::add_output_flags(*sub, f->sys, "data file (default '-': only the table, on stdout)");
  return {sub, [f]() {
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
