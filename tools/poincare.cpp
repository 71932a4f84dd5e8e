// SPDX-License-Identifier: MIT
// tapdyn poincare: Poincaré section (or stroboscopic section) of a flow as a data file.
#include <cmath>
#include <iostream>
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/app/plots.hpp"

namespace tapdyn::tools {

namespace {
struct PoincareFlags {
  cli::SystemFlags sys;
  app::IntegratorSpec integ;
  app::SectionSpec section;
  std::string axes;
};

/// Two variables drawn by --plot: given by --axes X,Y, else the first two variables left
/// after dropping the one with the largest |n_i| (the direction across the plane).
std::pair<int, int> plot_axes(const std::string& axes, const SystemInfo& e, const flows::SectionRequest& r) {
  const auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < e.variables.size(); ++i)
      if (e.variables[i] == name) return static_cast<int>(i);
    std::string known;
    for (const auto& v : e.variables) known += (known.empty() ? "" : ", ") + v;
    throw InvalidArgument("--axes: '" + name + "' is not a variable of " + e.name + "; known: " + known);
  };
  if (!axes.empty()) {
    const auto comma = axes.find(',');
    if (comma == std::string::npos || axes.find(',', comma + 1) != std::string::npos)
      throw InvalidArgument("--axes '" + axes + "': expected two variable names X,Y");
    const int a = index(axes.substr(0, comma)), b = index(axes.substr(comma + 1));
    if (a == b) throw InvalidArgument("--axes '" + axes + "': the two variables must differ");
    return {a, b};
  }
  int drop = -1;
  if (r.plane) r.plane->normal.cwiseAbs().maxCoeff(&drop);
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(e.variables.size()); ++i)
    if (i != drop) keep.push_back(i);
  if (keep.size() < 2) return {0, 1};  // a 2-variable flow: its section is a line; draw both
  return {keep[0], keep[1]};
}
}  // namespace

cli::Subcommand add_poincare(CLI::App& app) {
  auto f = std::make_shared<PoincareFlags>();
  auto* sub = app.add_subcommand("poincare", "Poincare section of a flow: crossings of a hyperplane, or stroboscopic samples");
  sub->footer(
      "Example: tapdyn poincare --system lorenz --plane z=27 --direction + --crossings 2000 -o lorenz.dat --plot lorenz.png\n"
      "         tapdyn poincare --system duffing --strobe 0 --crossings 5000 --transient 100 -o duffing.dat\n"
      "Columns: t (crossing time, time units), direction (+1: n.x increasing, -1: decreasing; +1 for --strobe),\n"
      "then every state variable by name. Several --ic: one block per orbit, separated by two blank lines.\n"
      "Crossings are located by Brent's method on the integrator's continuous extension, or with --henon by Henon's trick (docs/poincare.md).\n"
      "Exit 1 (file still written, status in its header) if an orbit stops reaching the section within --time\n"
      "or the integration fails; exit 2 for bad input.");
  cli::add_system_flags(*sub, f->sys);
  add_section_flags(*sub, f->section, 1000);
  add_section_transient(*sub, f->section);
  add_integrator_flags(*sub, f->integ);
  sub->add_option("--axes", f->axes, "the two variables drawn by --plot (default: two in-plane ones)")->type_name("X,Y");
  cli::add_output_flags(*sub, f->sys, "section file");
  return {sub, [f, sub]() {
            const auto sets = f->sys.assignments();
            const auto flow = flows::make_flow(f->sys.system, sets);
            const auto& e = flows::info(flow);
            const auto req = f->section.request(flow, f->integ.get(), given_flags(*sub));
            const auto ics = app::checked_ics(e, f->sys.initial_conditions());
            const auto [ax, ay] = plot_axes(f->axes, e, req);
            cli::check_outputs(f->sys);
            AtomicFile out(f->sys.output);

            std::vector<flows::SectionRun> runs;
            for (const auto& ic : ics) runs.push_back(flows::run_section(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), req));

            Provenance prov{"poincare", cli::command_line(), {}, {}};
            add_system_line(e, prov);
            for (const auto& a : flows::parameters(flow)) prov.add(a.name, a.value);
            flows::describe(req, e, prov);
            bool all_ok = true;
            for (const auto& r : runs) all_ok = all_ok && r.status == Status::ok;
            flows::write_section_table(runs, ics, e, prov, out);
            out.commit();
            for (std::size_t k = 0; k < runs.size(); ++k) {
              const auto& r = runs[k];
              const std::string who = runs.size() > 1 ? "orbit " + std::to_string(k) + ": " : "";
              if (r.status == Status::ok)
                cli::inform("poincare", who + std::to_string(r.points.size()) + " crossings");
              else
                cli::inform("poincare", who + std::string(to_string(r.status)) + ": " + r.message);
            }
            if (f->sys.output != "-") cli::inform("poincare", "wrote " + f->sys.output);
            std::size_t total = 0;
            for (const auto& r : runs) total += r.points.size();
            if (!f->sys.plot.empty() && total == 0) cli::inform("poincare", "no crossings: no picture drawn");
            if (!f->sys.plot.empty() && total > 0) {
              const std::string title = e.name + (req.plane ? " section " + f->section.plane : " stroboscopic section");
              app::plot_section_cloud(f->sys.output, f->sys.plot, title, e.variables[static_cast<std::size_t>(ax)],
                                           e.variables[static_cast<std::size_t>(ay)], ax + 3, ay + 3, runs.size());
              cli::inform("poincare", "wrote " + f->sys.plot);
            }
            return all_ok ? cli::exit_ok : cli::exit_failure;
          }};
}

const Registration register_poincare{"poincare", 140, add_poincare};

}  // namespace tapdyn::tools
