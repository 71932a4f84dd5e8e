// SPDX-License-Identifier: MIT
// tapdyn orbit: iterate a map and write the trajectory.
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/plots.hpp"
#include "tapdyn/app/runs.hpp"

namespace tapdyn::tools {

cli::Subcommand add_orbit(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    analysis::OrbitOptions opt{.transient = 0, .record = 1000};
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("orbit", "iterate a map from initial conditions and write the orbit");
  sub->footer("Example: tapdyn orbit --system henon --transient 100 --record 10000 -o henon.dat --plot henon.png\n"
              "Columns: ic, n (iteration count), the state variables. Exit 1 if an orbit escapes or becomes non-finite.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_fields(*sub, f->opt);
  cli::add_output_flags(*sub, f->sys, "orbit file");
  return {sub, [f]() {
            app::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
            app::validate(spec);
            analysis::validate(f->opt);
            cli::check_outputs(f->sys);
            const auto& entry = maps::find_map(spec.system);
            require_memory(app::orbit_memory(static_cast<long long>(app::effective_ics(spec).size()), f->opt.record,
                                             static_cast<int>(entry.variables.size())),
                           "--record = " + std::to_string(f->opt.record));
            AtomicFile out(f->sys.output);
            const auto runs = app::orbit_runs(spec, f->opt);
            app::write_orbit_table(spec, f->opt, runs, Provenance{"orbit", cli::command_line(), {}, {}}, out);
            bool failed = false;
            for (std::size_t i = 0; i < runs.size(); ++i) {
              if (runs[i].status == Status::ok) continue;
              failed = true;
              cli::inform("orbit", "ic " + std::to_string(i) + ": " + runs[i].message);
            }
            out.commit();
            if (f->sys.output != "-") cli::inform("orbit", "wrote " + f->sys.output);
            if (!f->sys.plot.empty() && entry.variables.size() >= 2) {
              app::plot_phase_portrait(f->sys.output, f->sys.plot, entry.name + " orbit", entry.variables[0],
                                            entry.variables[1], 3, 4, 1);
              cli::inform("orbit", "wrote " + f->sys.plot);
            } else if (!f->sys.plot.empty()) {
              app::plot_phase_portrait(f->sys.output, f->sys.plot, entry.name + " orbit", "n", entry.variables[0],
                                            2, 3, 1);
              cli::inform("orbit", "wrote " + f->sys.plot);
            }
            return failed ? cli::exit_failure : cli::exit_ok;
          }};
}

const Registration register_orbit{"orbit", 20, add_orbit};

}  // namespace tapdyn::tools
