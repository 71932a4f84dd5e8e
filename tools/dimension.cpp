// SPDX-License-Identifier: MIT
// tapdyn dimension: correlation dimension (Grassberger–Procaccia) of a point set.
#include <iostream>
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/dimension.hpp"
#include "tapdyn/app/runs.hpp"

namespace tapdyn::tools {

namespace {
struct DimensionFlags {
  cli::SystemFlags sys;
  IntegratorFlags integ;
  SectionFlags section;
  analysis::CorrelationDimensionOptions opt;
  std::string input, columns;
  long long points = 20000;
  long long transient = 1000;
};

}  // namespace

cli::Subcommand add_dimension(CLI::App& app) {
  auto f = std::make_shared<DimensionFlags>();
  auto* sub = app.add_subcommand("dimension", "correlation dimension D2 of a point set (Grassberger-Procaccia, CGAL kd-tree)");
  sub->footer(
      "Examples: tapdyn dimension --system henon --points 20000 -o henon_c.dat --plot henon_c.png\n"
      "          tapdyn dimension --input lorenz.dat --columns x,y\n"
      "          tapdyn dimension --system lorenz --plane z=27 --points 5000\n"
      "Writes C(r): columns r (state units), C (fraction of pairs closer than r), pairs, fitted (1 inside the\n"
      "fitted window). Prints D2 +- standard error and the fit range. Radii are fractions of the bounding-box\n"
      "diagonal. Exit 1 if no window has enough pairs or the orbit fails.");
  cli::add_system_flags(*sub, f->sys, /*required=*/false);  // --system, --system-file, --set, --ic
  sub->add_option("--input", f->input, "point file: a tapdyn data file or any whitespace table")->type_name("FILE");
  sub->add_option("--columns", f->columns,
                  "columns of --input, by name from the last '#' line (or 1-based numbers); default: all but t, direction, ic, n")
      ->type_name("X,Y");
  cli::bind_option(*sub, "points", f->points, "points generated with --system (map iterates or section crossings)");
  cli::bind_option(*sub, "transient", f->transient, "iterations (maps) or crossings (flows) dropped first with --system");
  f->section.add(*sub, 0, false);
  f->integ.add(*sub);
  cli::bind_fields(*sub, f->opt);
  cli::add_output_flags(*sub, f->sys, "C(r) file");
  return {sub, [f]() {
            if (f->input.empty() == f->sys.system.empty())
              throw InvalidArgument("give exactly one of --input FILE and --system NAME (or --system-file FILE)");
            analysis::validate(f->opt);
            if (f->points < 2) throw InvalidArgument("--points = " + std::to_string(f->points) + "; must be >= 2");
            if (f->transient < 0) throw InvalidArgument("--transient = " + std::to_string(f->transient) + "; must be >= 0");
            std::vector<Eigen::VectorXd> pts;
            std::vector<std::string> used;
            Provenance prov{"dimension", cli::command_line(), {}, {}};
            std::unique_ptr<AtomicFile> out;
            Status source_status = Status::ok;
            std::string source_message;
            const auto check_memory = [&](std::size_t dim) {
              require_memory(app::dimension_memory(f->points, static_cast<int>(dim)),
                             "--points = " + std::to_string(f->points));
            };
            const auto open_outputs = [&] {
              cli::check_outputs(f->sys, {}, true, {{f->input, "--input"}});
              out = std::make_unique<AtomicFile>(f->sys.output);
            };
            if (!f->input.empty()) {
              if (!f->sys.sets.empty() || !f->sys.ics.empty()) throw InvalidArgument("--set and --ic need --system, not --input");
              pts = app::read_points(f->input, f->columns, used);
              open_outputs();
              prov.add("input", f->input);
            } else if (flows::is_flow(f->sys.system)) {
              const auto flow = flows::make_flow(f->sys.system, f->sys.assignments());
              const auto& e = flows::info(flow);
              f->section.crossings = f->points;
              f->section.transient = f->transient;
              const auto req = f->section.request(flow, f->integ.get());
              auto ics = f->sys.initial_conditions();
              if (ics.size() > 1) throw InvalidArgument("--ic: give one initial condition");
              const std::vector<double> ic = ics.empty() ? e.default_ic : ics.front();
              e.check_ic(ic, "--ic");
              check_memory(e.variables.size());
              open_outputs();
              const auto run = flows::run_section(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), req);
              source_status = run.status;
              source_message = run.message;
              for (const auto& c : run.points) pts.push_back(c.state);
              used = e.variables;
              add_system_line(e, prov);
              for (const auto& a : flows::parameters(flow)) prov.add(a.name, a.value);
              std::string ic_text;
              for (double v : ic) ic_text += (ic_text.empty() ? "" : ",") + format_double(v);
              prov.add("ic", ic_text);
              flows::describe(req, e, prov);
            } else {
              if (!f->section.plane.empty() || f->section.strobe_opt->count() > 0 || f->section.henon)
                throw InvalidArgument("--plane, --strobe and --henon apply to flows; " + f->sys.system + " is a map");
              const app::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
              app::validate(spec);
              if (spec.ics.size() > 1) throw InvalidArgument("--ic: give one initial condition");
              analysis::OrbitOptions oo;
              oo.transient = f->transient;
              oo.record = f->points;
              oo.max_period = 1;
              check_memory(maps::find_map(spec.system).variables.size());
              open_outputs();
              auto runs = app::orbit_runs(spec, oo);
              source_status = runs.front().status;
              source_message = runs.front().message;
              pts = std::move(runs.front().points);
              used = maps::find_map(spec.system).variables;
              app::describe(spec, prov);
              prov.add("transient", f->transient);
              prov.add("points", f->points);
            }
            if (source_status != Status::ok) {
              cli::inform("dimension", std::string(to_string(source_status)) + ": " + source_message);
              if (pts.size() < 2) return cli::exit_failure;  // nothing committed: the temporary is removed
            }
            const auto r = analysis::correlation_dimension(pts, f->opt);
            app::write_dimension_table(r, f->opt, pts.size(), used, prov, *out);
            out->commit();
            if (r.status != Status::ok) {
              cli::inform("dimension", std::string(to_string(r.status)) + ": " + r.message);
              return cli::exit_failure;
            }
            std::cout << app::dimension_report(r, f->opt, pts.size(), used);
            if (f->sys.output != "-") cli::inform("dimension", "wrote " + f->sys.output);
            if (!f->sys.plot.empty()) {
              app::plot_correlation_sum(f->sys.output, f->sys.plot, f->input.empty() ? f->sys.system : f->input, r);
              cli::inform("dimension", "wrote " + f->sys.plot);
            }
            return source_status == Status::ok ? cli::exit_ok : cli::exit_failure;
          }};
}

const Registration register_dimension{"dimension", 150, add_dimension};

}  // namespace tapdyn::tools
