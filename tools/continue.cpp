// SPDX-License-Identifier: MIT
// tapdyn continue: pseudo-arclength continuation of a periodic orbit with bifurcation detection.
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include <cmath>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/continuation.hpp"

namespace tapdyn::tools {

cli::Subcommand add_continue(CLI::App& app) {
  struct Flags {
    cli::SystemFlags sys;
    app::ContinueConfig config;
    std::string param, direction = "up", plot_var;
    double start = std::nan("");
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("continue", "continue a periodic orbit in one parameter; locate LP, PD, NS, BC");
  sub->footer("Example: tapdyn continue --system holmes --set alpha=0.8 --param gamma=1.3:5 --start 2 --ic 4.2,6.28 \\\n"
              "           --max-period 16 -o branch.dat --plot branch.png\n"
              "       tapdyn continue --system com-map --set N=20 --param a=0.0001:0.01 --ic 3.4,6.3   (physical a in m)\n"
              "       tapdyn continue --system tapped-ball-2e --param a_cm=0.05:0.6 --ic 0,0          (tap maps: a_cm in cm)\n"
              "A physical parameter (com-map: e, a [m], omega [rad/s], T [s], N, g [m/s^2]) is continued through the\n"
              "published conversion gamma = 2 omega^2 a (1 + e) N / g (Blackmore et al., Physica D 273-274, 14 (2014));\n"
              "--set then takes physical parameters only. Events are reported in the continued parameter's unit.\n"
              "Events: LP fold, PD flip (period doubling), NS Neimark-Sacker, BC border collision (non-smooth maps).\n"
              "With --max-period the branch is switched at each flip onto the doubled period (cascades).\n"
              "Exit 1 if a branch failed (its part computed so far is still written).");
  cli::add_system_flags(*sub, f->sys);
  sub->add_option("--param", f->param, "continued parameter and interval NAME=FROM:TO, in the parameter's unit (tapdyn systems NAME); "
                  "a map parameter or, for com-map, a physical one (a in m, ...)")->required()->type_name("NAME=FROM:TO");
  sub->add_option_function<std::string>(
         "--start", [f](const std::string& v) { f->start = parse_double(v, "--start"); },
         "parameter value of the initial condition")
      ->type_name("X")
      ->default_str("FROM, or TO with --direction down");
  sub->add_option("--direction", f->direction, "up, down or both (from the start value)")->default_str("up");
  cli::bind_fields(*sub, f->config.options);
  sub->add_option("--plot-var", f->plot_var, "variable drawn by --plot (default: the system's usual one)");
  cli::add_output_flags(*sub, f->sys, "branch file");
  return {sub, [f]() {
            app::ContinueConfig& c = f->config;
            c.system = f->sys.system;
            c.sets = f->sys.assignments();
            const auto ics = f->sys.initial_conditions();
            if (ics.size() > 1) throw InvalidArgument("continue takes one --ic; got " + std::to_string(ics.size()));
            if (!ics.empty()) c.ic = ics.front();
            const ParamInterval range = parse_param_interval(f->param, "--param");
            c.param = range.name;
            c.from = range.from;
            c.to = range.to;
            if (f->direction == "up" || f->direction == "both") c.options.direction = 1;
            else if (f->direction == "down") c.options.direction = -1;
            else throw InvalidArgument("--direction '" + f->direction + "'; allowed: up, down, both");
            c.both_directions = f->direction == "both";
            c.start = std::isnan(f->start) ? (c.options.direction > 0 ? c.from : c.to) : f->start;
            app::validate(c);
            int var = -1;
            if (!f->plot_var.empty()) {
              const auto& vars = maps::find_map(c.system).variables;
              for (std::size_t i = 0; i < vars.size(); ++i)
                if (vars[i] == f->plot_var) var = static_cast<int>(i);
              if (var < 0) throw InvalidArgument("--plot-var '" + f->plot_var + "' is not a variable of " + c.system);
            }
            cli::check_outputs(f->sys);
            AtomicFile out(f->sys.output);
            const auto run = app::run_continuation(c);
            app::write_branches(c, run, Provenance{"continue", cli::command_line(), {}, {}}, out);
            out.commit();
            cli::note(app::continuation_report(c, run));
            if (f->sys.output != "-") cli::inform("continue", "wrote " + f->sys.output);
            if (!f->sys.plot.empty()) {
              app::plot_branches(c, f->sys.output, f->sys.plot, var);
              cli::inform("continue", "wrote " + f->sys.plot);
            }
            bool failed = false;
            for (const auto& r : run.results) failed = failed || r.status != Status::ok;
            return failed ? cli::exit_failure : cli::exit_ok;
          }};
}

const Registration register_continue{"continue", 80, add_continue};

}  // namespace tapdyn::tools
