// SPDX-License-Identifier: MIT
// `tapdyn hamiltonian` and `tapdyn invariants`: writers, pictures, the invariant report, the backends.
#include "tapdyn/app/hamiltonian.hpp"

#include <memory>
#include <variant>

#include "rows.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

namespace {
using hamiltonian::BecVortices;
using hamiltonian::Invariants;
using hamiltonian::is_magnets;
using hamiltonian::RunOutput;
using hamiltonian::space_dimension;
using hamiltonian::System;

void describe(const RunOutput& o, Provenance& p) {
  const auto& c = o.config;
  p.add("system", c.system);
  p.add("scheme", c.scheme);
  p.add("order", static_cast<long long>(o.order));
  p.add("symplectic", std::string(o.symplectic ? "yes" : "no"));
  p.add("dt", c.integrate.dt);
  p.add("steps", c.integrate.steps);
  p.add("record_every", c.integrate.record_every);
  if (!c.config.empty()) p.add("config", c.config);
  if (!c.case_file.empty()) p.add("case", c.case_file);
  if (c.config.rfind("random", 0) == 0) p.add("seed", c.seed);
  if (!is_magnets(o.system)) p.add("kirchhoff_units", std::string(c.kirchhoff_units ? "true" : "false"));
  if (std::holds_alternative<BecVortices>(o.system)) {
    p.add("omega0", c.omega0);
    p.add("radius", c.radius);
  }
  if (is_magnets(o.system)) {
    p.add("space_dimension", static_cast<long long>(c.space_dimension));
    p.add("trap", c.trap);
  }
  std::string g;
  for (double x : o.gamma) g += (g.empty() ? "" : ",") + format_double(x);
  p.add("gamma", g);
  p.add("status", std::string(to_string(o.result.status)));
  if (!o.result.message.empty()) p.add("message", o.result.message);
  p.add("conserved", std::string("H") + (o.conserved.linear ? ", linear impulse" : "") +
                         (o.conserved.angular ? ", angular impulse" : ""));
  for (const auto& r : o.references) p.note("reference: " + r);
}

std::vector<std::string> impulse_columns(const System& s) {
  if (!is_magnets(s)) return {"P_x", "P_y", "I"};
  const int n = space_dimension(s);
  if (n == 1) return {"p_x"};
  if (n == 2) return {"p_x", "p_y", "L_z"};
  return {"p_x", "p_y", "p_z", "L_x", "L_y", "L_z"};
}
void append_impulses(std::string& row, const System& s, const Invariants& inv) {
  auto add = [&row](double x) {
    row += ' ';
    append_double(row, x);
  };
  const int n = space_dimension(s);
  if (!is_magnets(s)) {
    add(inv.linear[0]);
    add(inv.linear[1]);
    add(inv.angular[0]);
  } else if (n == 1) {
    add(inv.linear[0]);
  } else if (n == 2) {
    add(inv.linear[0]);
    add(inv.linear[1]);
    add(inv.angular[2]);
  } else {
    for (double x : inv.linear) add(x);
    for (double x : inv.angular) add(x);
  }
}
}  // namespace

void write_trajectory(const RunOutput& o, Provenance p, AtomicFile& file) {
  describe(o, p);
  std::vector<std::string> cols{"t", "H"};
  for (const auto& s : impulse_columns(o.system)) cols.push_back(s);
  for (const auto& s : o.state_columns) cols.push_back(s);
  std::string text = table_header(p, cols);
  for (std::size_t i = 0; i < o.result.times.size(); ++i) {
    append_double(text, o.result.times[i]);
    text += ' ';
    append_double(text, o.result.invariants[i].energy);
    append_impulses(text, o.system, o.result.invariants[i]);
    detail::append_values(text, o.result.states[i].data(), static_cast<std::size_t>(o.result.states[i].size()));
    text += '\n';
  }
  file.write(text);
}

void write_invariant_errors(const RunOutput& o, const hamiltonian::InvariantErrors& e,
                            const hamiltonian::InvariantSummary& s, Provenance p, AtomicFile& file) {
  describe(o, p);
  detail::add_numbers(p, {{"max_rel_dH_T", s.max_energy_T},
                          {"max_rel_dH_10T", s.max_energy_10T},
                          {"ratio_10T_T", s.ratio},
                          {"secular_slope", s.slope},
                          {"max_rel_linear_impulse", s.max_linear},
                          {"max_rel_angular_impulse", s.max_angular}});
  p.note("columns: relative errors dH/H (signed), |dP|/sum|g||z0|, |dL|/sum|g||z0|^2 (see docs/hamiltonian.md)");
  std::string text = table_header(p, {"t", "rel_dH", "rel_dlinear", "rel_dangular"});
  for (std::size_t i = 0; i < e.t.size(); ++i) detail::append_row(text, {e.t[i], e.energy[i], e.linear[i], e.angular[i]});
  file.write(text);
}

void plot_trajectory(const std::string& data, const std::string& png, const RunOutput& o) {
  const std::string q = gnuplot_quote(data);
  const int n = static_cast<int>(o.gamma.size());
  const int first_state = 3 + static_cast<int>(impulse_columns(o.system).size());
  const int d = space_dimension(o.system);
  const bool planar = d >= 2;
  std::string s = "set multiplot layout 1,2 title " + gnuplot_quote(o.config.system + " with " + o.config.scheme) + "\n";
  s += "set datafile commentschars '#'\n";
  if (planar) {
    s += "set size ratio -1\nset title 'trajectories'\nset xlabel 'x'\nset ylabel 'y'\nplot ";
    for (int k = 0; k < n && k < 50; ++k) {
      const int cx = first_state + d * k;
      s += (k ? ", " : "") + q + " using " + std::to_string(cx) + ":" + std::to_string(cx + 1) + " with lines notitle";
    }
  } else {
    s += "set title 'trajectories'\nset xlabel 't'\nset ylabel 'x'\nplot ";
    for (int k = 0; k < n && k < 50; ++k)
      s += (k ? ", " : "") + q + " using 1:" + std::to_string(first_state + k) + " with lines notitle";
  }
  s += "\nset size noratio\nset logscale y\nset format y '10^{%L}'\nset title 'relative energy error'\n";
  s += "set xlabel 't'\nset ylabel '|H - H_0| / |H_0|'\n";
  s += "stats " + q + " using 2 every ::0::0 nooutput\nh0 = STATS_min\nhs = (abs(h0) > 0 ? abs(h0) : 1)\n";
  s += "plot " + q + " using 1:(abs($2 - h0) > 0 ? abs($2 - h0) / hs : NaN) with lines lw 1.5 notitle\n";
  s += "unset multiplot\n";
  render_png(png, s, 1400, 650);
}

void plot_invariant_errors(const std::string& data, const std::string& png, const RunOutput& o) {
  const std::string q = gnuplot_quote(data);
  std::string s = "set datafile commentschars '#'\nset logscale y\nset format y '10^{%L}'\n";
  s += "set title " + gnuplot_quote("invariant errors: " + o.config.system + " with " + o.config.scheme) + "\n";
  s += "set xlabel 't'\nset ylabel 'relative error'\nset key bottom right\n";
  s += "plot " + q + " using 1:(abs($2) > 0 ? abs($2) : NaN) with lines lw 1.5 title '|dH/H|'";
  if (o.conserved.linear) s += ", " + q + " using 1:($3 > 0 ? $3 : NaN) with lines title 'linear impulse'";
  if (o.conserved.angular) s += ", " + q + " using 1:($4 > 0 ? $4 : NaN) with lines title 'angular impulse'";
  s += "\n";
  render_png(png, s, 1000, 650);
}

std::string invariant_report(const RunOutput& o, const hamiltonian::InvariantSummary& s, double tolerance) {
  std::string r;
  r += "system " + o.config.system + ", scheme " + o.config.scheme + " (order " + std::to_string(o.order) +
       (o.symplectic ? ", symplectic" : ", not symplectic") + "), status " + std::string(to_string(o.result.status)) + "\n";
  if (!o.result.message.empty()) r += "message: " + o.result.message + "\n";
  r += "max |dH/H| over [0, T]:   " + format_double(s.max_energy_T) + "\n";
  r += "max |dH/H| over [0, 10T]: " + format_double(s.max_energy_10T) + " (ratio " + format_double(s.ratio) + ")\n";
  r += "secular slope of dH/H:    " + format_double(s.slope) + " per time unit\n";
  if (o.conserved.linear) r += "max linear impulse error: " + format_double(s.max_linear) + "\n";
  if (o.conserved.angular) r += "max angular impulse error: " + format_double(s.max_angular) + "\n";
  r += std::string(s.pass ? "PASS" : "FAIL") + " (tolerance " + format_double(tolerance) + ")\n";
  return r;
}

RunReport run_hamiltonian(const HamiltonianOptions& o) {
  RunReport r;
  AtomicFile out(o.output);
  const auto result = hamiltonian::run(o.config);
  const std::string drift = hamiltonian::drift_message(result, o.max_drift);
  Provenance prov{"hamiltonian", o.command_line, {}, {}};
  prov.add("invariant drift", drift.empty() ? "within --max-drift = " + format_double(o.max_drift) : drift);
  write_trajectory(result, prov, out);
  out.commit();
  if (!out.is_stdout()) r.written.push_back(o.output);
  r.status = result.result.status;
  if (r.status != Status::ok) {
    r.message = std::string(to_string(r.status)) + ": " + result.result.message;
    return r;
  }
  if (!drift.empty()) {
    r.check_failed = true;
    r.message = "invariant_drift: " + drift;
    return r;
  }
  if (!o.plot.empty()) {
    plot_trajectory(o.output, o.plot, result);
    r.written.push_back(o.plot);
  }
  return r;
}

RunReport run_invariants(const HamiltonianOptions& o, double tolerance) {
  RunReport r;
  std::unique_ptr<AtomicFile> out;
  if (o.output != "-") out = std::make_unique<AtomicFile>(o.output);
  const auto result = hamiltonian::run(o.config);
  const auto errors = hamiltonian::invariant_errors(result);
  const auto summary = hamiltonian::summarise(result, errors, tolerance);
  r.text = invariant_report(result, summary, tolerance);
  r.check_failed = !summary.pass;
  if (out) {
    write_invariant_errors(result, errors, summary, Provenance{"invariants", o.command_line, {}, {}}, *out);
    out->commit();
    r.written.push_back(o.output);
    if (!o.plot.empty()) {
      plot_invariant_errors(o.output, o.plot, result);
      r.written.push_back(o.plot);
    }
  }
  return r;
}

}  // namespace tapdyn::app
