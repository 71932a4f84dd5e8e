// SPDX-License-Identifier: MIT
// tapdyn lyapunov: Lyapunov spectrum of a map (QR method) with standard errors.
#include <cstdio>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/number.hpp"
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
              "Prints a table; -o writes one row per initial condition with columns lambda_1..k stderr_1..k.\n"
              "Exponents are per iteration (natural log). Exit 1 if an orbit escapes or becomes non-finite.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_fields(*sub, f->opt);
  cli::add_output_flags(*sub, f->sys, "data file");
  return {sub, [f]() {
            pipeline::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
            pipeline::validate(spec);
            if (f->sys.output == "-" && f->sys.plot.empty()) f->sys.output.clear();
            cli::SystemFlags outs = f->sys;
            if (outs.output.empty()) outs.output = "-";
            cli::check_outputs(outs);
            std::unique_ptr<AtomicFile> out;
            if (!f->sys.output.empty() && f->sys.output != "-") out = std::make_unique<AtomicFile>(f->sys.output);
            const auto results = pipeline::lyapunov_runs(spec, f->opt);
            const auto ics = pipeline::effective_ics(spec);
            int k = 0;
            for (const auto& r : results) k = std::max(k, static_cast<int>(r.exponents.size()));
            if (k == 0) k = f->opt.exponents;
            bool failed = false;
            std::string rows;
            for (std::size_t i = 0; i < results.size(); ++i) {
              const auto& r = results[i];
              std::string ic;
              for (std::size_t j = 0; j < ics[i].size(); ++j) ic += (j ? ", " : "") + format_double(ics[i][j]);
              std::cout << spec.system << " from (" << ic << "): " << f->opt.iterations << " iterations after "
                        << f->opt.transient << " transient, " << f->opt.blocks << " blocks\n";
              if (r.status != Status::ok) {
                std::cout << "  status " << to_string(r.status) << ": " << r.message << "\n";
                failed = true;
                continue;
              }
              std::printf("  %-3s %22s %12s\n", "i", "lambda_i", "stderr");
              for (int j = 0; j < r.exponents.size(); ++j) {
                std::printf("  %-3d %22s %12.3g\n", j + 1, format_double(r.exponents(j)).c_str(), r.standard_errors(j));
                rows += (j ? " " : "") + format_double(r.exponents(j));
              }
              for (int j = 0; j < r.standard_errors.size(); ++j) rows += " " + format_double(r.standard_errors(j));
              rows += "\n";
              if (r.exponents.size() == static_cast<int>(ics[i].size())) {
                std::cout << "  sum = " << format_double(r.exponents.sum()) << "   <ln|det J|> = "
                          << format_double(r.mean_log_det) << "   Kaplan-Yorke dimension = "
                          << format_double(analysis::kaplan_yorke_dimension(r.exponents)) << "\n";
              }
            }
            if (out) {
              Provenance prov{"lyapunov", cli::command_line(), {}, {}};
              pipeline::describe(spec, prov);
              analysis::LyapunovOptions o = f->opt;
              visit_fields(o, [&](std::string_view n, auto& v, const char*) {
                if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) prov.add(std::string(n), v);
                else prov.add(std::string(n), static_cast<long long>(v));
              });
              prov.note("method: QR (Householder) re-orthonormalisation every iteration; Benettin et al., Meccanica 15, 9 (1980)");
              prov.note("rows: one per initial condition whose orbit stayed finite; stderr over blocks");
              std::vector<std::string> cols;
              for (int j = 1; j <= k; ++j) cols.push_back("lambda_" + std::to_string(j));
              for (int j = 1; j <= k; ++j) cols.push_back("stderr_" + std::to_string(j));
              out->write(table_header(prov, cols));
              out->write(rows);
              out->commit();
              cli::inform("lyapunov", "wrote " + f->sys.output);
            }
            if (!f->sys.plot.empty() && !results.empty() && results[0].status == Status::ok) {
              // Running estimate after each block: cumulative mean of the block means.
              const auto& r = results[0];
              const std::string tmp = f->sys.plot + ".tmp.dat";
              {
                AtomicFile conv(tmp);
                std::string s = "# iterations lambda_1..k (running estimates)\n";
                Eigen::VectorXd acc = Eigen::VectorXd::Zero(r.exponents.size());
                const long long len = f->opt.iterations / f->opt.blocks;
                for (std::size_t b = 0; b < r.block_means.size(); ++b) {
                  acc += r.block_means[b];
                  s += std::to_string(static_cast<long long>(b + 1) * len);
                  for (int j = 0; j < acc.size(); ++j) s += " " + format_double(acc(j) / static_cast<double>(b + 1));
                  s += "\n";
                }
                conv.write(s);
                conv.commit();
              }
              pipeline::plot_lyapunov_convergence(tmp, f->sys.plot, spec.system + ": convergence of the Lyapunov exponents",
                                                  static_cast<int>(r.exponents.size()));
              std::remove(tmp.c_str());
              cli::inform("lyapunov", "wrote " + f->sys.plot);
            }
            return failed ? cli::exit_failure : cli::exit_ok;
          }};
}

}  // namespace tapdyn::tools
