// SPDX-License-Identifier: MIT
// tapdyn scan2d: largest Lyapunov exponent and period on a two-parameter grid.
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/app/sweep.hpp"

namespace tapdyn::tools {

cli::Subcommand add_scan2d(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    app::ScanConfig config;
    std::string param, param2, shard = "1/1", status;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("scan2d", "largest Lyapunov exponent and period on a two-parameter grid");
  sub->footer("Example: tapdyn scan2d --system henon --param a=0.9:1.4:200 --param2 b=0:0.35:150 -o scan.dat --plot scan.png\n"
              "Rows: one per cell whose orbit stayed bounded; --status lists every cell's status.");
  cli::add_system_flags(*sub, f->sys);
  sub->add_option("--param", f->param, "outer parameter NAME=FROM:TO:COUNT[:log]")->required();
  sub->add_option("--param2", f->param2, "inner parameter NAME=FROM:TO:COUNT[:log]")->required();
  cli::bind_fields(*sub, f->config.orbit);
  cli::bind_option(*sub, "lyapunov_iterations", f->config.lyap.iterations, "iterations of the exponent, from the orbit's end");
  cli::bind_option(*sub, "lyapunov_transient", f->config.lyap.transient, "tangent-vector alignment before averaging");
  sub->add_option("--shard", f->shard, "compute only slice K of N (join with 'tapdyn merge')")->default_str("1/1")->type_name("K/N");
  sub->add_option("--status", f->status, "also write every cell's status, period and iterations (not merged by 'tapdyn merge')")
      ->type_name("FILE")
      ->check(cli::file_name_check());
  sub->add_flag("--resume", f->config.dist.resume,
                "complete an interrupted MPI (or --resume) run from its checkpoint OUTPUT.chunks (docs/scaling.md)");
  cli::add_output_flags(*sub, f->sys, "scan file");
  cli::add_thread_flag(*sub, f->sys);
  return {sub, [f]() {
            app::ScanConfig& c = f->config;
            c.system = f->sys.system;
            c.sets = f->sys.assignments();
            const auto ics = f->sys.initial_conditions();
            if (ics.size() > 1) throw InvalidArgument("scan2d takes one --ic; got " + std::to_string(ics.size()));
            if (!ics.empty()) c.ic = ics.front();
            c.param = parse_param_range(f->param, "--param");
            c.param2 = parse_param_range(f->param2, "--param2");
            c.shard = parse_shard(f->shard, "--shard");
            c.threads = f->sys.threads;
            app::validate(c);
            namespace dist = app::distributed;
            // MPI workers compute; only rank 0 writes (workers' files discard what they get).
            const bool worker = dist::is_worker();
            if (!worker) cli::check_outputs(f->sys, {{f->status, "--status"}});
            c.dist.checkpoint = dist::checkpoint_dir(f->sys.output);
            AtomicFile out = worker ? AtomicFile(AtomicFile::Discard{}) : AtomicFile(f->sys.output);
            std::unique_ptr<AtomicFile> status;
            if (!f->status.empty()) status = (worker ? std::make_unique<AtomicFile>(AtomicFile::Discard{}) : std::make_unique<AtomicFile>(f->status));
            const auto summary = app::run_scan2d(
                c, Provenance{"scan2d", dist::without_resume(cli::command_line()), {}, {}}, out, status.get());
            if (worker) return cli::exit_ok;
            out.commit();
            if (status) status->commit();
            dist::remove_checkpoint(c.dist.checkpoint);
            if (dist::last_stats().used) cli::inform("scan2d", dist::last_stats().summary());
            cli::inform("scan2d", std::to_string(summary.orbits) + " cells: " + std::to_string(summary.ok) + " ok, " +
                                      std::to_string(summary.escaped) + " escaped, " +
                                      std::to_string(summary.non_finite) + " non-finite");
            if (f->sys.output != "-") cli::inform("scan2d", "wrote " + f->sys.output);
            if (!f->sys.plot.empty()) {
              app::plot_scan2d(f->sys.output, f->sys.plot, maps::find_map(c.system).name + " scan", c.param,
                                    c.param2);
              cli::inform("scan2d", "wrote " + f->sys.plot);
            }
            return cli::exit_ok;
          }};
}

const Registration register_scan2d{"scan2d", 50, add_scan2d};

}  // namespace tapdyn::tools
