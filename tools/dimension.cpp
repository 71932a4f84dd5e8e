// SPDX-License-Identifier: MIT
// tapdyn dimension: correlation dimension (Grassberger–Procaccia) of a point set.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/pipeline/runs.hpp"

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

/// Points from a whitespace table: `#` lines are the header, the last one names the
/// columns; --columns picks them by name (or by 1-based number when there is no header).
std::vector<Eigen::VectorXd> read_points(const std::string& path, const std::string& columns,
                                         std::vector<std::string>& used) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read '" + path + "'");
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::string line;
  long long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.rfind("#", 0) == 0) {
      if (rows.empty()) {
        names.clear();
        std::istringstream s(line.substr(1));
        for (std::string n; s >> n;) names.push_back(n);
      }
      continue;
    }
    std::istringstream s(line);
    std::vector<double> row;
    for (std::string w; s >> w;) row.push_back(parse_double(w, "--input '" + path + "' line " + std::to_string(lineno)));
    if (row.empty()) continue;
    if (!rows.empty() && row.size() != rows.front().size())
      throw InvalidArgument("--input '" + path + "' line " + std::to_string(lineno) + " has " + std::to_string(row.size()) +
                            " columns; earlier rows have " + std::to_string(rows.front().size()));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InvalidArgument("--input '" + path + "' has no data rows");
  const std::size_t width = rows.front().size();
  if (names.size() != width) names.clear();  // last '#' line is not a list of column names
  std::vector<std::size_t> pick;
  if (columns.empty()) {
    // Default: every column except the index and time columns tapdyn writes.
    for (std::size_t c = 0; c < width; ++c) {
      const std::string n = names.empty() ? "" : names[c];
      if (n == "t" || n == "direction" || n == "ic" || n == "n" || n == "crossing") continue;
      pick.push_back(c);
    }
  } else {
    std::stringstream s(columns);
    for (std::string w; std::getline(s, w, ',');) {
      std::size_t c = width;
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == w) c = k;
      if (c == width && names.empty() && !w.empty() && w.find_first_not_of("0123456789") == std::string::npos) {
        c = std::stoul(w) - 1;
        if (std::stoul(w) == 0 || c >= width) c = width;
      }
      if (c == width) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw InvalidArgument("--columns: no column '" + w + "' in '" + path + "'; " +
                              (names.empty() ? "the file has no names, use numbers 1.." + std::to_string(width)
                                             : "known: " + known));
      }
      pick.push_back(c);
    }
  }
  if (pick.empty()) throw InvalidArgument("--input '" + path + "': no columns selected; use --columns");
  for (auto c : pick) used.push_back(names.empty() ? std::to_string(c + 1) : names[c]);
  std::vector<Eigen::VectorXd> pts;
  pts.reserve(rows.size());
  for (const auto& row : rows) {
    Eigen::VectorXd p(static_cast<Eigen::Index>(pick.size()));
    for (std::size_t k = 0; k < pick.size(); ++k) p(static_cast<Eigen::Index>(k)) = row[pick[k]];
    pts.push_back(p);
  }
  return pts;
}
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
  sub->add_option("--system", f->sys.system, "map or flow generating the points (see 'tapdyn systems')");
  sub->add_option("--set", f->sys.sets, "NAME=VALUE: set a parameter (repeatable)")->type_name("NAME=VALUE");
  sub->add_option("--ic", f->sys.ics, "initial condition X,Y,... (default: the system's)")->type_name("X,Y");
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
              throw InvalidArgument("give exactly one of --input FILE and --system NAME");
            analysis::validate(f->opt);
            if (f->points < 2) throw InvalidArgument("--points = " + std::to_string(f->points) + "; must be >= 2");
            if (f->transient < 0) throw InvalidArgument("--transient = " + std::to_string(f->transient) + "; must be >= 0");
            std::vector<Eigen::VectorXd> pts;
            std::vector<std::string> used;
            Provenance prov{"dimension", cli::command_line(), {}, {}};
            std::unique_ptr<AtomicFile> out;
            Status source_status = Status::ok;
            std::string source_message;
            const auto open_outputs = [&] {
              cli::check_outputs(f->sys);
              out = std::make_unique<AtomicFile>(f->sys.output);
            };
            if (!f->input.empty()) {
              if (!f->sys.sets.empty() || !f->sys.ics.empty()) throw InvalidArgument("--set and --ic need --system, not --input");
              pts = read_points(f->input, f->columns, used);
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
              if (static_cast<int>(ic.size()) != flows::dimension(flow))
                throw InvalidArgument("--ic has " + std::to_string(ic.size()) + " values; " + e.name + " needs " +
                                      std::to_string(flows::dimension(flow)));
              open_outputs();
              const auto run = flows::run_section(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), req);
              source_status = run.status;
              source_message = run.message;
              for (const auto& c : run.points) pts.push_back(c.state);
              used = e.variables;
              prov.add("system", e.name);
              for (const auto& a : flows::parameters(flow)) prov.add(a.name, a.value);
              describe_section(req, e, prov);
            } else {
              if (!f->section.plane.empty() || f->section.strobe_opt->count() > 0)
                throw InvalidArgument("--plane and --strobe apply to flows; " + f->sys.system + " is a map");
              const pipeline::RunSpec spec{f->sys.system, f->sys.assignments(), f->sys.initial_conditions()};
              pipeline::validate(spec);
              if (spec.ics.size() > 1) throw InvalidArgument("--ic: give one initial condition");
              analysis::OrbitOptions oo;
              oo.transient = f->transient;
              oo.record = f->points;
              oo.max_period = 1;
              open_outputs();
              auto runs = pipeline::orbit_runs(spec, oo);
              source_status = runs.front().status;
              source_message = runs.front().message;
              pts = std::move(runs.front().points);
              used = maps::find_map(spec.system).variables;
              pipeline::describe(spec, prov);
              prov.add("transient", f->transient);
              prov.add("points", f->points);
            }
            if (source_status != Status::ok) {
              cli::inform("dimension", std::string(to_string(source_status)) + ": " + source_message);
              if (pts.size() < 2) return cli::exit_failure;  // nothing committed: the temporary is removed
            }
            std::string cols;
            for (const auto& c : used) cols += (cols.empty() ? "" : ",") + c;
            prov.add("columns", cols);
            prov.add("n_points", static_cast<long long>(pts.size()));
            visit_fields(f->opt, [&](std::string_view name, auto& v, const char*) {
              if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) prov.add(std::string(name), v);
              else prov.add(std::string(name), static_cast<long long>(v));
            });
            const auto r = analysis::correlation_dimension(pts, f->opt);
            prov.add("status", std::string(to_string(r.status)));
            if (r.status == Status::ok) {
              prov.add("D2", r.dimension);
              prov.add("D2_standard_error", r.standard_error);
              prov.add("fit_r_min", r.fit_r_min);
              prov.add("fit_r_max", r.fit_r_max);
              prov.add("slope_spread", r.slope_spread);
            }
            std::string text = table_header(prov, {"r", "C", "pairs", "fitted"});
            for (std::size_t k = 0; k < r.radius.size(); ++k) {
              append_double(text, r.radius[k]);
              text += ' ';
              append_double(text, r.correlation[k]);
              const bool fitted = r.status == Status::ok && static_cast<int>(k) >= r.fit_begin &&
                                  static_cast<int>(k) < r.fit_begin + f->opt.fit_points;
              text += ' ' + std::to_string(r.pairs[k]) + (fitted ? " 1\n" : " 0\n");
            }
            out->write(text);
            out->commit();
            if (r.status != Status::ok) {
              cli::inform("dimension", std::string(to_string(r.status)) + ": " + r.message);
              return cli::exit_failure;
            }
            std::cout << "D2 = " << format_double(std::round(r.dimension * 1e4) / 1e4) << " +- "
                      << format_double(std::round(r.standard_error * 1e4) / 1e4) << " (" << pts.size() << " points in "
                      << cols << "; fit over r = " << format_double(r.fit_r_min) << " .. " << format_double(r.fit_r_max)
                      << ", " << f->opt.fit_points << " radii, local-slope spread " << format_double(r.slope_spread) << ")\n";
            if (f->sys.output != "-") cli::inform("dimension", "wrote " + f->sys.output);
            if (!f->sys.plot.empty()) {
              const double a = std::log(r.correlation[static_cast<std::size_t>(r.fit_begin)]) -
                               r.dimension * std::log(r.fit_r_min);
              std::string s = "set datafile commentschars '#'\nset logscale xy\nset format y '10^{%L}'\n";
              s += "set title " + gnuplot_quote(( f->input.empty() ? f->sys.system : f->input) + ": correlation sum, D_2 = " +
                                                format_double(std::round(r.dimension * 1e3) / 1e3) + " +- " +
                                                format_double(std::round(r.standard_error * 1e3) / 1e3)) + "\n";
              s += "set xlabel 'r'\nset ylabel 'C(r)'\nset key top left\n";
              s += "plot " + gnuplot_quote(f->sys.output) + " using 1:($2 > 0 ? $2 : 1/0) with linespoints pt 7 ps 0.6 lc rgb '#102040' title 'C(r)', " +
                   gnuplot_quote(f->sys.output) + " using 1:($4 > 0 ? $2 : 1/0) with points pt 6 ps 1.6 lc rgb '#b02020' title 'fitted window', " +
                   "exp(" + format_double(a) + ") * x**" + format_double(r.dimension) + " with lines lc rgb '#b02020' dt 2 title 'fit'\n";
              render_png(f->sys.plot, s, 900, 700);
              cli::inform("dimension", "wrote " + f->sys.plot);
            }
            return source_status == Status::ok ? cli::exit_ok : cli::exit_failure;
          }};
}

}  // namespace tapdyn::tools
