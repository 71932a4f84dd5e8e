// SPDX-License-Identifier: MIT
// tapdyn fit: reading section data, one fit per group, the table, the scaling summary, the picture.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "tapdyn/app/fit.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/app/dem_run.hpp"

namespace tapdyn::app {

namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

double parse_number(const std::string& text, const std::string& what) { return parse_double(text, what); }

/// Units of the real-valued case keys (docs/methods/dem.md), for the sweep value's label.
std::string case_unit(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> u{
      {"diameter", "cm"},      {"density", "g/cm^3"}, {"k1", "dyn/cm"}, {"restitution", "1"},
      {"gravity", "cm/s^2"},   {"amplitude", "cm"},   {"tap_duration", "s"}, {"tap_start", "s"},
      {"frequency", "Hz"},     {"initial_gap", "cm"}, {"min_flight", "s"}};
  for (const auto& [k, v] : u)
    if (k == key) return v;
  return "case units";
}


/// Sets case key `key` from its text in a header line; returns false if it is not a case key.
bool set_case_key(dem::DemCase& c, const std::string& key, const std::string& text, const std::string& where) {
  bool found = false;
  visit_fields(c, [&](std::string_view name, auto& ref, const char*) {
    if (name != key) return;
    found = true;
    using T = std::remove_reference_t<decltype(ref)>;
    if constexpr (std::is_same_v<T, double>) ref = parse_number(text, where + " " + key);
    else if constexpr (std::is_same_v<T, long long>) ref = static_cast<long long>(parse_number(text, where + " " + key));
    else if constexpr (std::is_same_v<T, std::string>) ref = text;
    else ref = text == "true";
  });
  return found;
}

dem::TapSection section_of(const std::vector<double>& v, std::size_t at) {
  dem::TapSection s;
  s.tap = static_cast<long long>(v[at + 0]);
  s.t_start = v[at + 1];
  s.com_y_start = v[at + 2];
  s.com_v_start = v[at + 3];
  const int oc = static_cast<int>(v[at + 4]);
  s.outcome = oc == 0 ? dem::TapOutcome::flew : oc == 2 ? dem::TapOutcome::in_flight : dem::TapOutcome::stayed;
  s.chatters = static_cast<long long>(v[at + 5]);
  s.took_off = oc != 1;
  s.t_takeoff = v[at + 6];
  s.com_y_takeoff = v[at + 7];
  s.v_takeoff = v[at + 8];
  s.floor_v_takeoff = v[at + 9];
  s.t_apex = v[at + 10];
  s.com_y_apex = v[at + 11];
  s.impacted = v[at + 12] != 0.0;
  s.t_impact = v[at + 13];
  s.phase_impact = v[at + 14];
  s.v_impact = v[at + 15];
  s.floor_y_impact = v[at + 16];
  s.floor_v_impact = v[at + 17];
  return s;
}

void append_cell(std::string& row, double v) {
  if (!row.empty() && row.back() != '\n') row += ' ';
  append_double(row, v);
}

}  // namespace

FitPhysical physical_of(const dem::DemCase& c) {
  FitPhysical p;
  p.a_cm = c.amplitude;
  p.tau_s = c.tap_duration;
  p.T_s = 1.0 / c.frequency;
  p.g_cm_s2 = c.gravity;
  p.e = c.restitution;
  p.N = static_cast<double>(c.n_spheres);
  p.min_flight_s = c.min_flight;
  return p;
}

SectionData read_section_data(const std::string& path) {
  const TableText t = read_table_text(path);
  const std::vector<std::string> sc = dem_section_columns();
  SectionData d;
  d.path = path;
  const std::string not_sections = "--input " + path + ": not section data (a taps.dat of tapdyn dem or a dem-column "
                                   "sweep file of tapdyn sweep --system dem-column): ";
  std::size_t offset = 0;
  if (t.columns == sc) {
    d.sweep = false;
  } else if (t.columns.size() == sc.size() + 3 && t.columns[1] == "status" && t.columns[2] == "period" &&
             std::equal(sc.begin(), sc.end(), t.columns.begin() + 3)) {
    d.sweep = true;
    d.param = t.columns[0];
    offset = 3;
  } else {
    std::string got;
    for (const auto& c : t.columns) got += (got.empty() ? "" : " ") + c;
    throw InvalidArgument(not_sections + "its columns are '" + (got.empty() ? std::string("(none)") : got) +
                          "', expected '" + sc.front() + " " + sc[1] + " ...' (taps.dat) or 'PARAM status period tap ...'");
  }
  // The case from the header: `key = value` (taps.dat) or `case key = value` (sweep files).
  dem::DemCase c;
  bool floor_seen = false;
  long long keys = 0;
  for (const auto& line : t.header) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::string key = trim(line.substr(0, eq));
    const std::string val = trim(line.substr(eq + 3));
    if (d.sweep) {
      if (key.rfind("case ", 0) != 0) continue;
      key = key.substr(5);
    }
    if (key == "title") continue;
    if (set_case_key(c, key, val, "header line")) {
      ++keys;
      floor_seen = floor_seen || key == "floor";
    }
  }
  if (keys == 0)
    throw InvalidArgument(not_sections + "its header has no case keys (amplitude, tap_duration, frequency, ...)");
  if (floor_seen && c.floor != "periodic")
    throw InvalidArgument("--input " + path + ": the case's floor is '" + c.floor +
                          "'; the reduced maps are tap-to-tap maps of periodic taps (floor = periodic)");
  d.param_unit = d.sweep ? case_unit(d.param) : "";
  std::istringstream body(t.body);
  std::string line;
  long long lineno = 0;
  while (std::getline(body, line)) {
    ++lineno;
    if (trim(line).empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> v;
    std::string tok;
    while (ls >> tok) v.push_back(parse_number(tok, "--input " + path + " data line " + std::to_string(lineno)));
    if (v.size() != t.columns.size())
      throw InvalidArgument("--input " + path + ": data line " + std::to_string(lineno) + " has " +
                            std::to_string(v.size()) + " values, the header " + std::to_string(t.columns.size()) + " columns");
    const double value = d.sweep ? v[0] : 0.0;
    if (d.groups.empty() || (d.sweep && d.groups.back().value != value)) {
      SectionGroup g;
      g.value = value;
      dem::DemCase gc = c;
      if (d.sweep) {
        visit_fields(gc, [&](std::string_view name, auto& ref, const char*) {
          if constexpr (std::is_same_v<std::remove_reference_t<decltype(ref)>, double>)
            if (name == d.param) ref = value;
        });
      }
      g.physical = physical_of(gc);
      d.groups.push_back(std::move(g));
    }
    SectionGroup& g = d.groups.back();
    if (d.sweep) g.run_status = static_cast<int>(v[1]);
    if (g.run_status == 0) g.taps.push_back(section_of(v, offset));
  }
  if (d.groups.empty()) throw InvalidArgument("--input " + path + ": no data rows");
  return d;
}

namespace {

/// Weighted straight line and weighted mean ratio over the converged fits (see ScalingLine).
ScalingLine scaling_line(const std::string& model, const std::string& name, std::size_t j,
                         const std::vector<FitResult>& fits, const std::vector<FitPhysical>& phys) {
  ScalingLine s;
  s.param = name;
  std::vector<double> x, y, w, rr, rw;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (fits[i].status != FitStatus::converged) continue;
    const double xp = physical_counterpart(model, name, phys[i]);
    const double se = fits[i].std_errors[j];
    if (!std::isfinite(xp) || !(se > 0.0)) continue;
    x.push_back(xp);
    y.push_back(fits[i].params[j]);
    w.push_back(1.0 / (se * se));
    if (xp != 0.0) {
      rr.push_back(fits[i].params[j] / xp);
      rw.push_back(xp * xp / (se * se));
    }
  }
  s.points = static_cast<long long>(x.size());
  if (!rr.empty()) {
    double sw = 0.0, swr = 0.0;
    for (std::size_t i = 0; i < rr.size(); ++i) sw += rw[i], swr += rw[i] * rr[i];
    s.ratio_mean = swr / sw;
    double chi = 0.0;
    for (std::size_t i = 0; i < rr.size(); ++i) chi += rw[i] * (rr[i] - s.ratio_mean) * (rr[i] - s.ratio_mean);
    // The standard error of a weighted mean, inflated by the scatter when it exceeds the errors
    // (Birge ratio, χ²/(n − 1) > 1): the values disagree more than their own errors say.
    const double birge = rr.size() > 1 ? std::max(1.0, chi / static_cast<double>(rr.size() - 1)) : 1.0;
    s.ratio_se = std::sqrt(birge / sw);
  }
  const bool varies = !x.empty() && *std::max_element(x.begin(), x.end()) > *std::min_element(x.begin(), x.end());
  if (x.size() >= 3 && varies) {
    double c0, c1, cov00, cov01, cov11, chisq;
    if (gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq) ==
        GSL_SUCCESS) {
      // gsl_fit_wlinear's covariance takes the weights as exact; scale it by the scatter about the
      // line (χ²/(n − 2), when > 1) as for the ratio.
      const double birge = std::max(1.0, chisq / static_cast<double>(x.size() - 2));
      s.regression = true;
      s.intercept = c0;
      s.slope = c1;
      s.intercept_se = std::sqrt(cov00 * birge);
      s.slope_se = std::sqrt(cov11 * birge);
    }
  }
  return s;
}

std::string counterpart_text(const std::string& model, const std::string& p) {
  if (p == "gamma" && model == "com-map") return "2 omega^2 a (1 + e) N / g (omega = pi/tau; Blackmore et al. 2014)";
  if (p == "gamma" && model == "holmes") return "2 Omega^2 a (1 + e) / g (Omega = 2 pi/T; Holmes 1982, one ball)";
  if (p == "rho" || p == "alpha" || p == "e" || p == "e_launch") return "the spheres' restitution e";
  if (p == "a_cm") return "the tap amplitude a (cm)";
  if (p == "P") return "omega T";
  return "the case value";
}

}  // namespace

FitRunSummary run_fit(const FitRunConfig& c, const SectionData& data, Provenance base, AtomicFile& out) {
  check_fit_model(c.model);
  validate(c.model, c.options);
  if (c.skip < 0) throw InvalidArgument("--skip = " + std::to_string(c.skip) + "; must be >= 0");
  FitRunSummary sum;
  sum.sweep = data.sweep;
  sum.param_label = data.param + " (" + data.param_unit + ")";
  std::vector<FitPhysical> phys;
  std::vector<std::vector<dem::TapSection>> sets;
  for (const auto& g : data.groups) {
    FitPhysical p = g.physical;
    for (const auto& [k, v] : c.sets) set_physical(p, k, v);
    phys.push_back(p);
    std::vector<dem::TapSection> t;
    for (const auto& s : g.taps)
      if (s.tap >= c.skip) t.push_back(s);
    sets.push_back(std::move(t));
  }
  // Fit every group; a single file's too-few error is bad input (exit 2), a sweep value's a status.
  for (std::size_t i = 0; i < data.groups.size(); ++i) {
    FitOptions o = c.options;
    o.physical = phys[i];
    sum.values.push_back(data.groups[i].value);
    if (data.sweep && (data.groups[i].run_status != 0 || sets[i].empty())) {
      FitResult r;
      r.model = c.model;
      r.status = FitStatus::too_few;
      r.message = data.groups[i].run_status != 0 ? "the DEM run of this value failed (status " +
                                                       std::to_string(data.groups[i].run_status) + ")"
                                                 : "no taps after --skip";
      sum.fits.push_back(r);
      continue;
    }
    try {
      sum.fits.push_back(fit_model(c.model, sets[i], o));
    } catch (const InvalidArgument& e) {
      if (!data.sweep) throw;
      FitResult r;
      r.model = c.model;
      r.status = FitStatus::too_few;
      r.message = e.what();
      sum.fits.push_back(r);
    }
  }
  // Names and observables from the first fit that has them.
  std::vector<std::string> names, units, obs, obs_units;
  for (const auto& f : sum.fits)
    if (!f.names.empty()) {
      names = f.names, units = f.units, obs = f.observables, obs_units = f.observable_units;
      break;
    }
  if (data.sweep)
    for (std::size_t j = 0; j < names.size(); ++j)
      if (std::isfinite(physical_counterpart(c.model, names[j], phys.front())))
        sum.scaling.push_back(scaling_line(c.model, names[j], j, sum.fits, phys));

  // Provenance and header.
  base.add("model", c.model);
  base.add("input", c.input + (data.sweep ? " (dem-column sweep over " + data.param + ", " +
                                                std::to_string(data.groups.size()) + " values)"
                                          : " (taps.dat)"));
  base.add("skip", c.skip);
  for (const auto& [k, v] : c.sets) base.add("set " + k, v);
  {
    const FitPhysical& p = phys.front();
    std::string fixed = "a_cm = " + format_double(p.a_cm) + " cm, tau_s = " + format_double(p.tau_s) + " s, T_s = " +
                        format_double(p.T_s) + " s, g_cm_s2 = " + format_double(p.g_cm_s2) + " cm/s^2, e = " +
                        format_double(p.e) + ", N = " + format_double(p.N) + ", min_flight_s = " + format_double(p.min_flight_s) + " s";
    base.add(data.sweep ? "physical (first value; the swept key varies)" : "physical", fixed);
  }
  std::string obsline, fitline;
  for (std::size_t k = 0; k < obs.size(); ++k) obsline += (k ? ", " : "") + obs[k] + " [" + obs_units[k] + "]";
  for (std::size_t j = 0; j < names.size(); ++j) fitline += (j ? ", " : "") + names[j] + " [" + units[j] + "]";
  base.add("fitted", fitline);
  base.add("observables", obsline);
  for (const auto& [n, v] : c.options.fixed) base.add("fix " + n, v);
  for (const auto& [n, v] : c.options.initial) base.add("initial " + n, v);
  for (const auto& [n, v] : c.options.sigma) base.add("sigma " + n, v);
  base.add("rest_tolerance_cm", c.options.rest_tolerance_cm);
  if (!std::isnan(c.options.rest_height_cm)) base.add("rest_height_cm", c.options.rest_height_cm);
  base.add("max_iterations", static_cast<long long>(c.options.max_iterations));
  base.add("xtol", c.options.xtol);
  base.add("gtol", c.options.gtol);
  base.add("ftol", c.options.ftol);
  base.add("rcond_min", c.options.rcond_min);
  base.note("method: nonlinear least squares on one-step (tap-to-tap) residuals predicted - observed, GSL "
            "multifit_nlinear (trust region, Levenberg-Marquardt, central-difference Jacobian); two-stage weights: "
            "each observable's sigma is its residual RMS at a first fit (docs/methods/fit.md)");
  base.note("std errors: sqrt(diag(s^2 (J^T J)^-1)), s^2 = chi2/dof (gsl_multifit_nlinear_covar); 0 unless status 0");
  base.note("status: 0 converged, 1 not_converged, 2 singular (a parameter not identified), 3 too_few taps or failed "
            "DEM run; a row with status != 0 has zeros for the numbers");
  base.note("mapping of the section data: docs/methods/fit.md; reproduce: the command line above on the same input");
  for (const auto& s : sum.scaling) {
    std::string l = "scaling " + s.param + "_eff vs " + counterpart_text(c.model, s.param) + ": ";
    if (s.regression)
      l += "slope " + format_double(s.slope) + " +- " + format_double(s.slope_se) + ", intercept " +
           format_double(s.intercept) + " +- " + format_double(s.intercept_se) + "; ";
    l += "mean ratio eff/physical " + format_double(s.ratio_mean) + " +- " + format_double(s.ratio_se) + " over " +
         std::to_string(s.points) + " converged values";
    base.note(l);
  }
  std::vector<std::string> cols;
  if (data.sweep) cols.push_back(data.param + "[" + data.param_unit + "]");
  cols.push_back("status");
  for (std::size_t j = 0; j < names.size(); ++j) cols.push_back(names[j] + "[" + units[j] + "]");
  for (std::size_t j = 0; j < names.size(); ++j) cols.push_back(names[j] + "_se[" + units[j] + "]");
  for (std::size_t j = 0; j < names.size(); ++j)
    cols.push_back(names[j] + "_physical[" + units[j] + "]");
  for (std::size_t k = 0; k < obs.size(); ++k) cols.push_back("rms_" + obs[k] + "[" + obs_units[k] + "]");
  for (const char* n : {"taps_used", "n_residuals", "dof", "reduced_chi2", "iterations"}) cols.emplace_back(n);
  std::string rows;
  for (std::size_t i = 0; i < sum.fits.size(); ++i) {
    const FitResult& f = sum.fits[i];
    std::string row;
    if (data.sweep) append_cell(row, sum.values[i]);
    append_cell(row, code(f.status));
    const bool ok = f.status == FitStatus::converged;
    for (std::size_t j = 0; j < names.size(); ++j) append_cell(row, ok ? f.params[j] : 0.0);
    for (std::size_t j = 0; j < names.size(); ++j) append_cell(row, ok ? f.std_errors[j] : 0.0);
    for (std::size_t j = 0; j < names.size(); ++j) {
      const double pv = physical_counterpart(c.model, names[j], phys[i]);
      append_cell(row, std::isfinite(pv) ? pv : 0.0);
    }
    for (std::size_t k = 0; k < obs.size(); ++k) append_cell(row, ok ? f.rms[k] : 0.0);
    append_cell(row, static_cast<double>(ok ? f.taps_used : 0));
    append_cell(row, static_cast<double>(ok ? f.n_residuals : 0));
    append_cell(row, static_cast<double>(ok ? f.dof : 0));
    append_cell(row, ok ? f.reduced_chi2 : 0.0);
    append_cell(row, static_cast<double>(ok ? f.iterations : 0));
    rows += row + "\n";
  }
  // A single fit that failed writes nothing (its numbers are not a result); a sweep writes every
  // value with its status.
  if (data.sweep || sum.fits.front().status == FitStatus::converged) out.write(table_header(base, cols) + rows);

  // Human-readable summary.
  std::ostringstream s;
  s << "model: " << c.model << " fitted to " << c.input << (data.sweep ? " (sweep over " + data.param + ")" : "") << "\n";
  s << "observables (one-step residuals): " << obsline << "\n";
  long long conv = 0;
  for (std::size_t i = 0; i < sum.fits.size(); ++i) {
    const FitResult& f = sum.fits[i];
    conv += f.status == FitStatus::converged ? 1 : 0;
    s << (data.sweep ? data.param + " = " + format_double(sum.values[i]) + ": " : std::string()) << to_string(f.status);
    if (f.status == FitStatus::converged) {
      for (std::size_t j = 0; j < f.names.size(); ++j) {
        const double pv = physical_counterpart(c.model, f.names[j], phys[i]);
        s << ", " << f.names[j] << " = " << format_double(f.params[j]) << " +- " << format_double(f.std_errors[j]);
        if (std::isfinite(pv)) s << " (physical " << format_double(pv) << ")";
      }
      s << "; rms";
      for (std::size_t k = 0; k < f.observables.size(); ++k)
        s << " " << f.observables[k] << " " << format_double(f.rms[k]) << " " << f.observable_units[k];
      s << "; taps " << f.taps_used << ", dof " << f.dof << ", chi2/dof " << format_double(f.reduced_chi2);
    } else {
      s << ": " << f.message;
    }
    s << "\n";
  }
  if (data.sweep) s << "converged: " << conv << " of " << sum.fits.size() << " values\n";
  for (const auto& l : sum.scaling) {
    s << "scaling of " << l.param << "_eff against " << counterpart_text(c.model, l.param) << ": ";
    if (l.regression)
      s << "slope " << format_double(l.slope) << " +- " << format_double(l.slope_se) << ", intercept "
        << format_double(l.intercept) << " +- " << format_double(l.intercept_se) << "; ";
    s << "eff/physical = " << format_double(l.ratio_mean) << " +- " << format_double(l.ratio_se) << " (" << l.points
      << " values)\n";
  }
  sum.text = s.str();
  return sum;
}

void plot_fit(const std::string& data, const std::string& png, const FitRunSummary& s, const std::string& title) {
  std::vector<std::string> names, units;
  for (const auto& f : s.fits)
    if (!f.names.empty()) {
      names = f.names, units = f.units;
      break;
    }
  if (names.empty()) throw InvalidArgument("--plot: no fit produced parameters; nothing to draw");
  const std::size_t p = names.size();
  const int off = s.sweep ? 1 : 0;  // column offset of the sweep value
  std::string g = "set datafile commentschars '#'\n";
  g += "set multiplot layout " + std::to_string(p) + ",1 title " + gnuplot_quote(title) + "\n";
  g += "set termoption noenhanced\nset key below\nset grid\n";
  for (std::size_t j = 0; j < p; ++j) {
    const std::string pc = std::to_string(off + 2 + j), se = std::to_string(off + 2 + p + j),
                      ph = std::to_string(off + 2 + 2 * p + j), st = std::to_string(off + 1);
    g += "set ylabel " + gnuplot_quote(names[j] + " (" + units[j] + ")") + "\n";
    if (s.sweep) {
      g += "set xlabel " + gnuplot_quote(s.param_label) + "\n";
      g += "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
      g += "plot " + gnuplot_quote(data) + " using 1:($" + st + " == 0 ? $" + pc + " : 1/0):" + se +
           " with yerrorbars pt 7 ps 0.8 lc rgb '#102040' title 'fitted (+- 1 std error; converged values)', '' using 1:" + ph + " with linespoints pt 6 lc rgb '#c03020' title 'physical counterpart'\n";
    } else {
      g += "set xrange [-0.5:1.5]\nset xtics ('fitted' 0, 'physical' 1)\nunset xlabel\n";
      g += "plot " + gnuplot_quote(data) + " using (0):($" + st + " == 0 ? $" + pc + " : 1/0):" + se +
           " with yerrorbars pt 7 lc rgb '#102040' title 'fitted', '' using (1):" + ph +
           " with points pt 6 ps 1.5 lc rgb '#c03020' title 'physical'\n";
      g += "unset xtics\nset xtics\nset autoscale x\n";
    }
  }
  g += "unset multiplot\n";
  render_png(png, g, 1000, 330 * static_cast<int>(p) + 60);
}

}  // namespace tapdyn::app
