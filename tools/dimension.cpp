// SPDX-License-Identifier: MIT
// tapdyn dimension: correlation dimension (Grassberger–Procaccia) of a point set. Binds the
// flags; the backend is app::run_dimension_command.
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/dimension_command.hpp"

namespace tapdyn::tools {

cli::Subcommand add_dimension(CLI::App& app) {
  auto f = std::make_shared<app::DimensionCommand>();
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
  add_section_flags(*sub, f->section, 0, false);
  add_integrator_flags(*sub, f->integrator);
  cli::bind_fields(*sub, f->opt);
  cli::add_output_flags(*sub, f->sys, "C(r) file");
  return with_backend(sub, f, &app::run_dimension_command);
}

const Registration register_dimension{"dimension", 150, add_dimension};

}  // namespace tapdyn::tools
