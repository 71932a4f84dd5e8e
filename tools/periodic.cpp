// SPDX-License-Identifier: MIT
// tapdyn periodic: periodic orbits of a map by Newton's method, with multipliers and stability.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/app/continuation.hpp"

namespace tapdyn::tools {

cli::Subcommand add_periodic(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    app::PeriodicConfig config;
    long long seed = 1;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("periodic", "periodic orbits by Newton on F^p(x) = x, with multipliers and stability");
  sub->footer("Example: tapdyn periodic --system logistic --set r=4 --period 5 --seeds 2000\n"
              "Orbits of minimal period p, deduplicated; -o writes one row per orbit point.\n"
              "Exit 1 if no orbit was found.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_option(*sub, "period", f->config.options.period, "period p of the orbits");
  cli::bind_option(*sub, "seeds", f->config.seeds, "random Newton seeds from the system's initial-condition box");
  cli::bind_option(*sub, "seed", f->seed, "seed of the random Newton seeds");
  cli::bind_option(*sub, "max_iterations", f->config.options.max_iterations, "Newton iterations per seed");
  cli::bind_option(*sub, "tolerance", f->config.options.tolerance, "Newton tolerance on |F^p(x) - x| (relative)");
  cli::add_output_flags(*sub, f->sys, "orbit table");
  return {sub, [f]() {
            app::PeriodicConfig& c = f->config;
            c.system = f->sys.system;
            c.sets = f->sys.assignments();
            c.ics = f->sys.initial_conditions();
            if (f->seed < 0) throw InvalidArgument("--seed = " + std::to_string(f->seed) + "; must be >= 0");
            c.seed = static_cast<unsigned long long>(f->seed);
            app::validate(c);
            if (!f->sys.plot.empty()) throw InvalidArgument("periodic has no --plot; draw the orbit table with gnuplot");
            cli::check_outputs(f->sys);
            std::unique_ptr<AtomicFile> out;
            if (f->sys.output != "-") out = std::make_unique<AtomicFile>(f->sys.output);
            const auto run = app::find_orbits(c);
            std::cout << app::orbits_report(c, run);
            if (out) {
              app::write_orbits(c, run, Provenance{"periodic", cli::command_line(), {}, {}}, *out);
              out->commit();
              cli::inform("periodic", "wrote " + f->sys.output);
            }
            return run.orbits.empty() ? cli::exit_failure : cli::exit_ok;
          }};
}

const Registration register_periodic{"periodic", 70, add_periodic};

}  // namespace tapdyn::tools
