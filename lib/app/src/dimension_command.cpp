// SPDX-License-Identifier: MIT
#include "tapdyn/app/dimension_command.hpp"

#include <functional>
#include <iostream>
#include <memory>

#include "tapdyn/app/dimension.hpp"
#include "tapdyn/app/runs.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app {

namespace {
/// Refuses a run whose points would not fit in memory, before any is computed.
void check_memory(const DimensionCommand& f, std::size_t dim) {
  require_memory(dimension_memory(f.points, static_cast<int>(dim)), "--points = " + std::to_string(f.points));
}

/// The points of the run and where they came from.
struct Points {
  std::vector<Eigen::VectorXd> points;
  std::vector<std::string> used;  ///< variable (column) names
  Status status = Status::ok;
  std::string message;
};

/// Section crossings of a flow (flows::run_section).
Points flow_points(const DimensionCommand& f, Provenance& prov, const std::function<void()>& open_outputs) {
  Points p;
  const auto flow = flows::make_flow(f.sys.system, f.sys.assignments());
  const auto& e = flows::info(flow);
  SectionSpec section = f.section;
  section.crossings = f.points;
  section.transient = f.transient;
  const auto req = section.request(flow, f.integrator.get(), f.given);
  const std::vector<double> ic = checked_ics(e, f.sys.initial_conditions(), true).front();
  check_memory(f, e.variables.size());
  open_outputs();
  const auto run =
      flows::run_section(flow, Eigen::Map<const Eigen::VectorXd>(ic.data(), static_cast<Eigen::Index>(ic.size())), req);
  p.status = run.status;
  p.message = run.message;
  for (const auto& c : run.points) p.points.push_back(c.state);
  p.used = e.variables;
  add_system_line(e, prov);
  for (const auto& a : flows::parameters(flow)) prov.add(a.name, a.value);
  std::string ic_text;
  for (double v : ic) ic_text += (ic_text.empty() ? "" : ",") + format_double(v);
  prov.add("ic", ic_text);
  flows::describe(req, e, prov);
  return p;
}

/// The orbit of a map (orbit_runs).
Points map_points(const DimensionCommand& f, Provenance& prov, const std::function<void()>& open_outputs) {
  if (!f.section.plane.empty() || f.given.has("--strobe") || f.section.henon)
    throw InvalidArgument("--plane, --strobe and --henon apply to flows; " + f.sys.system + " is a map");
  const RunSpec spec{f.sys.system, f.sys.assignments(), f.sys.initial_conditions()};
  validate(spec);
  if (spec.ics.size() > 1) throw InvalidArgument("--ic: give one initial condition");
  analysis::OrbitOptions oo;
  oo.transient = f.transient;
  oo.record = f.points;
  oo.max_period = 1;
  check_memory(f, maps::find_map(spec.system).variables.size());
  open_outputs();
  auto runs = orbit_runs(spec, oo);
  Points p;
  p.status = runs.front().status;
  p.message = runs.front().message;
  p.points = std::move(runs.front().points);
  p.used = maps::find_map(spec.system).variables;
  describe(spec, prov);
  prov.add("transient", f.transient);
  prov.add("points", f.points);
  return p;
}
}  // namespace

Status run_dimension_command(const DimensionCommand& f) {
  if (f.input.empty() == f.sys.system.empty())
    throw InvalidArgument("give exactly one of --input FILE and --system NAME (or --system-file FILE)");
  analysis::validate(f.opt);
  if (f.points < 2) throw InvalidArgument("--points = " + std::to_string(f.points) + "; must be >= 2");
  if (f.transient < 0) throw InvalidArgument("--transient = " + std::to_string(f.transient) + "; must be >= 0");
  Provenance prov{"dimension", cli::command_line(), {}, {}};
  std::unique_ptr<AtomicFile> out;
  const std::function<void()> open_outputs = [&] {
    cli::check_outputs(f.sys, {}, true, {{f.input, "--input"}});
    out = std::make_unique<AtomicFile>(f.sys.output);
  };
  Points p;
  if (!f.input.empty()) {
    if (!f.sys.sets.empty() || !f.sys.ics.empty()) throw InvalidArgument("--set and --ic need --system, not --input");
    p.points = read_points(f.input, f.columns, p.used);
    open_outputs();
    prov.add("input", f.input);
  } else if (flows::is_flow(f.sys.system)) {
    p = flow_points(f, prov, open_outputs);
  } else {
    p = map_points(f, prov, open_outputs);
  }
  if (p.status != Status::ok) {
    cli::inform("dimension", std::string(to_string(p.status)) + ": " + p.message);
    if (p.points.size() < 2) return p.status;  // nothing committed: the temporary is removed
  }
  const auto r = analysis::correlation_dimension(p.points, f.opt);
  write_dimension_table(r, f.opt, p.points.size(), p.used, prov, *out);
  out->commit();
  if (r.status != Status::ok) {
    cli::inform("dimension", std::string(to_string(r.status)) + ": " + r.message);
    return r.status;
  }
  std::cout << dimension_report(r, f.opt, p.points.size(), p.used);
  if (f.sys.output != "-") cli::inform("dimension", "wrote " + f.sys.output);
  if (!f.sys.plot.empty()) {
    plot_correlation_sum(f.sys.output, f.sys.plot, f.input.empty() ? f.sys.system : f.input, r);
    cli::inform("dimension", "wrote " + f.sys.plot);
  }
  return p.status;
}

}  // namespace tapdyn::app
