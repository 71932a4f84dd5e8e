// SPDX-License-Identifier: MIT
// `tapdyn compare`: the DEM and the BSR on one case, S(t), the m0 fit, the files (one set), pictures, backend.
#include "tapdyn/app/compare.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <exception>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "rows.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {
namespace {

dem::RunResult run_dem_recorded(const dem::DemCase& c) {
  const dem::DemSetup d = dem::build(c);
  dem::RunOptions opt = d.options;
  opt.record_trajectories = true;
  opt.record_samples = true;
  return dem::run(d.params, d.y0, d.v0, opt);
}

/// DEM output times and heights (rows of N), from the flattened (t, y_1..y_N, v_1..v_N) records.
void dem_table(const dem::RunResult& r, long long n, std::vector<double>& t, std::vector<double>& y) {
  const auto N = static_cast<std::size_t>(n), row = 1 + 2 * N;
  t.clear();
  y.clear();
  for (std::size_t i = 0; i + row <= r.trajectories.size(); i += row) {
    t.push_back(r.trajectories[i]);
    y.insert(y.end(), r.trajectories.begin() + static_cast<std::ptrdiff_t>(i + 1),
             r.trajectories.begin() + static_cast<std::ptrdiff_t>(i + 1 + N));
  }
}

/// The DEM's output interval (it is rounded to a whole number of its steps).
double dem_interval(const std::vector<double>& t) {
  if (t.size() < 2) throw InvalidArgument("compare: the DEM run has fewer than two output times");
  return t[1] - t[0];
}

/// The BSR sampled at the DEM's output times k·interval, up to the DEM's last one.
bsr::RunResult run_bsr_sampled(BsrCaseSetup& s, double interval, double last) {
  s.options.output_interval = interval;
  s.options.duration = last;
  s.options.record_fields = false;
  return run_bsr_case(s);
}

/// Sum of squared differences (cm²) over the first `rows` rows, and the count of rows compared.
double sum_squares(const std::vector<double>& a, const std::vector<double>& b, std::size_t rows, std::size_t n) {
  double s = 0.0;
  for (std::size_t i = 0; i < rows * n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

}  // namespace

void separation(const std::vector<double>& times, const std::vector<double>& dem_y, const std::vector<double>& bsr_y,
                long long n, double diameter, Comparison& c) {
  if (n < 1) throw InvalidArgument("separation: n = " + std::to_string(n) + "; must be >= 1");
  const auto N = static_cast<std::size_t>(n);
  const std::size_t rows = std::min({times.size(), dem_y.size() / N, bsr_y.size() / N});
  if (dem_y.size() % N != 0 || bsr_y.size() % N != 0)
    throw InvalidArgument("separation: trajectory tables are not rows of " + std::to_string(n) + " heights");
  c.times.assign(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(rows));
  c.separation.assign(rows, 0.0);
  c.worst.assign(rows, 0);
  c.max_separation = 0.0;
  c.time_of_max = rows > 0 ? times[0] : 0.0;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < N; ++k) {
      const double s = std::abs(bsr_y[i * N + k] - dem_y[i * N + k]);
      if (s > c.separation[i]) {
        c.separation[i] = s;
        c.worst[i] = static_cast<long long>(k + 1);
      }
    }
    if (c.separation[i] > c.max_separation) {
      c.max_separation = c.separation[i];
      c.time_of_max = times[i];
    }
  }
  c.misfit = rows > 0 ? std::sqrt(sum_squares(dem_y, bsr_y, rows, N) / static_cast<double>(rows * N)) / diameter : 0.0;
}

double misfit_at(const dem::DemCase& c, const BsrCaseOptions& o, const dem::RunResult& dem_run, double m0) {
  BsrCaseOptions oo = o;
  oo.m0 = m0;
  BsrCaseSetup s;
  try {
    s = build_bsr_case(c, oo);
  } catch (const InvalidArgument&) {
    return 10.0;  // the column does not relax at this m0: counted as 10 d everywhere (the penalty below)
  }
  std::vector<double> t, y;
  dem_table(dem_run, c.n_spheres, t, y);
  const bsr::RunResult r = run_bsr_sampled(s, dem_interval(t), t.back());
  const auto N = static_cast<std::size_t>(c.n_spheres);
  const std::size_t rows = std::min(t.size(), r.markers.size() / N);
  const double ss = sum_squares(y, r.markers, rows, N) / (c.diameter * c.diameter);
  const double missing = static_cast<double>((t.size() - rows) * N);
  return std::sqrt((ss + 100.0 * missing) / static_cast<double>(t.size() * N));
}

Comparison compare(const dem::DemCase& c, const BsrCaseOptions& o_in, const M0FitOptions& fit) {
  if (fit.enabled && !(fit.low > 0.0 && fit.low < 1.0 && fit.high > 1.0 && std::isfinite(fit.high)))
    throw InvalidArgument("fit bracket [" + format_double(fit.low) + ", " + format_double(fit.high) +
                          "] x m0; must satisfy 0 < low < 1 < high");
  if (fit.enabled && fit.scan_points < 3)
    throw InvalidArgument("fit scan_points = " + std::to_string(fit.scan_points) + "; must be >= 3");
  Comparison out;
  BsrCaseOptions o = o_in;
  // Room for the tallest column of the fit: the hydrostatic height scales like m0^(−1/2).
  if (fit.enabled && o.height == 0.0)
    o.height = static_cast<double>(c.n_spheres) * c.diameter / std::sqrt(fit.low) + 2.0;
  out.setup = build_bsr_case(c, o);  // validates the case and the BSR options before the DEM runs
  out.dem = run_dem_recorded(c);
  if (out.dem.status != Status::ok) return out;  // a numerical failure of the DEM: nothing to compare
  std::vector<double> t, y;
  dem_table(out.dem, c.n_spheres, t, y);
  BsrCaseOptions chosen = o;
  if (fit.enabled) {
    M0FitResult& f = out.fit;
    f.m0_start = out.setup.params.m0;
    auto eval = [&](double x) {
      const double m0 = f.m0_start * std::exp(x);
      const double v = misfit_at(c, o, out.dem, m0);
      f.evaluated_m0.push_back(m0);
      f.evaluated_misfit.push_back(v);
      return v;
    };
    const double x0 = std::log(fit.low), x1 = std::log(fit.high);
    const auto np = static_cast<std::size_t>(fit.scan_points);
    std::vector<double> xs(np), fs(np);
    for (std::size_t k = 0; k < np; ++k) {
      xs[k] = x0 + (x1 - x0) * static_cast<double>(k) / static_cast<double>(np - 1);
      fs[k] = eval(xs[k]);
    }
    const auto kb = static_cast<std::size_t>(std::min_element(fs.begin(), fs.end()) - fs.begin());
    double xbest = xs[kb], fbest = fs[kb];
    f.status = Status::not_converged;
    if (kb == 0 || kb + 1 == np) {
      f.message = "misfit smallest at the bracket edge m0 = " + format_double(f.m0_start * std::exp(xbest)) +
                  "; widen the bracket";
    } else {
      // C++ exceptions must not unwind through GSL's C frames: the callback stores the first
      // one, returns a large misfit, and it is rethrown after the minimiser is freed.
      struct Callback {
        decltype(eval)* fn;
        std::exception_ptr error;
      } cb{&eval, nullptr};
      gsl_function F;
      F.function = [](double x, void* p) {
        auto* cbp = static_cast<Callback*>(p);
        if (cbp->error) return 1e300;
        try {
          return (*cbp->fn)(x);
        } catch (...) {
          cbp->error = std::current_exception();
          return 1e300;
        }
      };
      F.params = &cb;
      gsl_error_handler_t* old = gsl_set_error_handler_off();
      gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
      int st = gsl_min_fminimizer_set_with_values(m, &F, xbest, fbest, xs[kb - 1], fs[kb - 1], xs[kb + 1], fs[kb + 1]);
      if (st != GSL_SUCCESS) {
        f.message = std::string("gsl_min_fminimizer_set: ") + gsl_strerror(st);
      } else {
        for (f.iterations = 0; f.iterations < fit.max_iterations;) {
          ++f.iterations;
          st = gsl_min_fminimizer_iterate(m);
          if (st != GSL_SUCCESS) {
            f.message = std::string("gsl_min_fminimizer_iterate: ") + gsl_strerror(st);
            break;
          }
          st = gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), fit.tolerance, 0.0);
          if (st == GSL_SUCCESS) {
            f.status = Status::ok;
            f.message = "converged: ln m0 bracket width < " + format_double(fit.tolerance);
            break;
          }
        }
        if (f.status != Status::ok && f.message.empty())
          f.message = "no convergence in " + std::to_string(fit.max_iterations) + " iterations";
        xbest = gsl_min_fminimizer_x_minimum(m);
        fbest = gsl_min_fminimizer_f_minimum(m);
      }
      gsl_min_fminimizer_free(m);
      gsl_set_error_handler(old);
      if (cb.error) std::rethrow_exception(cb.error);
    }
    f.m0 = f.m0_start * std::exp(xbest);
    f.misfit = fbest;
    chosen.m0 = f.m0;
    out.setup = build_bsr_case(c, chosen);
  }
  out.bsr = run_bsr_sampled(out.setup, dem_interval(t), t.back());
  const auto N = static_cast<std::size_t>(c.n_spheres);
  const std::size_t rows = std::min(t.size(), out.bsr.markers.size() / N);
  for (std::size_t i = 0; i < rows; ++i)
    if (std::abs(out.bsr.times[i] - t[i]) > 1e-9 * std::max(1.0, t[i]))
      throw InvalidArgument("compare: BSR output time " + format_double(out.bsr.times[i]) + " s differs from the DEM's " +
                            format_double(t[i]) + " s");
  separation(t, y, out.bsr.markers, c.n_spheres, c.diameter, out);
  out.ke_dem.clear();
  for (std::size_t i = 0; i < out.times.size() && i < out.dem.samples.size(); ++i) out.ke_dem.push_back(out.dem.samples[i].ke);
  out.ke_bsr.assign(out.bsr.ke.begin(), out.bsr.ke.begin() + static_cast<std::ptrdiff_t>(std::min(rows, out.bsr.ke.size())));
  // Empty when a run failed before its first output: no maximum, the curves normalise to 0.
  out.ke_max_dem = out.ke_dem.empty() ? 0.0 : *std::max_element(out.ke_dem.begin(), out.ke_dem.end());
  out.ke_max_bsr = out.ke_bsr.empty() ? 0.0 : *std::max_element(out.ke_bsr.begin(), out.ke_bsr.end());
  double sq = 0.0;
  const std::size_t nk = std::min(out.ke_dem.size(), out.ke_bsr.size());
  out.ke_max_difference = 0.0;
  for (std::size_t i = 0; i < nk; ++i) {
    const double a = out.ke_max_dem > 0.0 ? out.ke_dem[i] / out.ke_max_dem : 0.0;
    const double b = out.ke_max_bsr > 0.0 ? out.ke_bsr[i] / out.ke_max_bsr : 0.0;
    out.ke_max_difference = std::max(out.ke_max_difference, std::abs(a - b));
    sq += (a - b) * (a - b);
  }
  out.ke_rms_difference = nk > 0 ? std::sqrt(sq / static_cast<double>(nk)) : 0.0;
  return out;
}

namespace {
/// Where m0 came from: fitted, given, or derived (kernel: the hydrostatic value; contact: 1).
std::string m0_source(const Comparison& r) {
  if (r.fit.status != Status::not_run) return "fitted";
  return r.setup.m0_given ? "given" : "derived (no fit)";
}
using detail::append_row;
}  // namespace

const std::vector<std::string>& comparison_files() {
  static const std::vector<std::string> names{"separation.dat", "ke.dat",     "dem_trajectories.dat",     "bsr_markers.dat",
                                              "summary.dat",    "fit.dat",    "compare_trajectories.png", "compare_ke.png"};
  return names;
}

void write_comparison(const dem::DemCase& c, const Comparison& r, const Provenance& base, OutputSet& set) {
  const auto N = static_cast<std::size_t>(c.n_spheres);
  const double d = c.diameter;
  Provenance p = base;
  p.add("compare.scheme", to_string(r.setup.scheme));
  p.add("compare.closure", r.setup.scheme == BsrScheme::lagrangian ? bsr::lagrangian::to_string(r.setup.lparams.closure)
                                                               : std::string("kernel"));
  p.add("compare.m0_source", m0_source(r));
  detail::add_numbers(p, {{"compare.m0", r.setup.params.m0},
                          {"compare.max_S", r.max_separation},
                          {"compare.max_S_over_d", r.max_separation / d},
                          {"compare.time_of_max_S", r.time_of_max},
                          {"compare.misfit_over_d", r.misfit},
                          {"compare.ke_max_dem", r.ke_max_dem},
                          {"compare.ke_max_bsr", r.ke_max_bsr},
                          {"compare.ke_max_difference", r.ke_max_difference},
                          {"compare.ke_rms_difference", r.ke_rms_difference}});
  if (r.fit.status != Status::not_run) {
    p.add("fit.status", std::string(to_string(r.fit.status)));
    p.add("fit.message", r.fit.message);
    detail::add_numbers(p, {{"fit.m0_start", r.fit.m0_start}, {"fit.m0", r.fit.m0}, {"fit.misfit_over_d", r.fit.misfit}});
    p.add("fit.iterations", r.fit.iterations);
    p.add("fit.evaluations", static_cast<long long>(r.fit.evaluated_m0.size()));
  }
  p.note("S(t) = max_i |y_i^BSR(t) - y_i^DEM(t)|: Blackmore et al. eq. (10); misfit = RMS over times and spheres / d");
  {
    std::string b;
    for (std::size_t i = 0; i < r.times.size(); ++i)
      append_row(b, {r.times[i], r.separation[i], r.separation[i] / d, static_cast<double>(r.worst[i])});
    set.write_table("separation.dat", p, {"t", "S", "S_over_d", "sphere"}, b);
  }
  {
    std::string b;
    const std::size_t nk = std::min(r.ke_dem.size(), r.ke_bsr.size());
    for (std::size_t i = 0; i < nk; ++i)
      append_row(b, {r.times[i], r.ke_dem[i], r.ke_bsr[i], r.ke_max_dem > 0.0 ? r.ke_dem[i] / r.ke_max_dem : 0.0,
              r.ke_max_bsr > 0.0 ? r.ke_bsr[i] / r.ke_max_bsr : 0.0});
    Provenance q = p;
    q.note("KE_n := KE/KE_max (paper Fig. 6), each curve normalised by its own maximum");
    set.write_table("ke.dat", q, {"t", "ke_dem", "ke_bsr", "ken_dem", "ken_bsr"}, b);
  }
  {
    std::string b;
    std::vector<std::string> names{"t"};
    detail::numbered_columns(names, "y_", N);
    std::vector<double> t, y;
    dem_table(r.dem, c.n_spheres, t, y);
    for (std::size_t i = 0; i < t.size(); ++i) {
      append_double(b, t[i]);
      detail::append_values(b, &y[i * N], N);
      b += '\n';
    }
    set.write_table("dem_trajectories.dat", p, names, b);
    Provenance q = p;
    q.add("bsr.status", std::string(to_string(r.bsr.status)));
    q.add("bsr.message", r.bsr.message);
    set.write_table("bsr_markers.dat", q, marker_columns(c.n_spheres), marker_rows(r.bsr, c.n_spheres));
  }
  {
    std::string b;
    append_row(b, {r.setup.params.m0, r.max_separation / d, r.time_of_max, r.misfit, r.ke_max_difference, r.ke_rms_difference,
            r.fit.status == Status::not_run ? 0.0 : static_cast<double>(r.fit.iterations),
            r.fit.status == Status::ok ? 1.0 : 0.0});
    set.write_table("summary.dat", p,
                    {"m0", "max_S_over_d", "t_max_S", "misfit_over_d", "ke_max_diff", "ke_rms_diff", "fit_iterations",
                     "fit_converged"},
                    b);
  }
  if (r.fit.status != Status::not_run) {
    std::string b;
    for (std::size_t i = 0; i < r.fit.evaluated_m0.size(); ++i)
      append_row(b, {static_cast<double>(i + 1), r.fit.evaluated_m0[i], r.fit.evaluated_misfit[i]});
    set.write_table("fit.dat", p, {"evaluation", "m0", "misfit_over_d"}, b);
  }
}

std::vector<std::string> plot_comparison(const dem::DemCase& c, const Comparison& r, const std::string& dir) {
  std::vector<std::string> written;
  const std::string dt = gnuplot_quote(dir + "/dem_trajectories.dat"), bm = gnuplot_quote(dir + "/bsr_markers.dat"),
                    sp = gnuplot_quote(dir + "/separation.dat"), ke = gnuplot_quote(dir + "/ke.dat");
  const long long n = c.n_spheres;
  {
    std::string s = "set datafile commentschars '#'\nset multiplot\n";
    s += "set lmargin at screen 0.1\nset rmargin at screen 0.97\n";
    s += "set origin 0,0.3\nset size 1,0.7\nset tmargin at screen 0.93\nset bmargin at screen 0.36\n";
    char m0[32];
    std::snprintf(m0, sizeof m0, "%.4g", r.setup.params.m0);  // the title only; the files hold every digit
    s += "set title " + gnuplot_quote(c.title + ": DEM (solid) and BSR (dashed), m0 = " + m0) + "\n";
    s += "set ylabel 'y (cm)'\nset format x ''\nset key top left\nset autoscale xfix\nset offsets 0, 0, graph 0.15, 0\n";
    s += "plot for [k=2:" + std::to_string(n + 1) + "] " + dt + " using 1:k with lines lw 1.2 lc rgb '#102040' title (k==2 ? 'DEM' : ''), \\\n";
    s += "     for [k=3:" + std::to_string(n + 2) + "] " + bm + " using 1:k with lines lw 1.2 dt 2 lc rgb '#c03020' title (k==3 ? 'BSR' : ''), \\\n";
    s += "     " + bm + " using 1:2 with lines lw 1 lc rgb '#808080' title 'floor'\n";
    s += "unset title\nset offsets 0, 0, 0, 0\nset tmargin at screen 0.33\nset bmargin at screen 0.08\nset format x '%g'\n";
    s += "set xlabel 't (s)'\nset ylabel 'S / d'\nset key off\n";
    s += "plot " + sp + " using 1:3 with lines lw 1.5 lc rgb '#207020'\nunset multiplot\n";
    written.push_back(dir + "/compare_trajectories.png");
    render_png(written.back(), s, 1000, 900);
  }
  {
    std::string s = "set datafile commentschars '#'\n";
    s += "set title " + gnuplot_quote(c.title + ": normalised kinetic energy KE/KE_{max}") + "\n";
    s += "set xlabel 't (s)'\nset ylabel 'KE / KE_{max}'\nset yrange [0:1.05]\nset autoscale xfix\nset key top right\n";
    s += "plot " + ke + " using 1:4 with lines lw 1.5 lc rgb '#102040' title 'DEM', " + ke +
         " using 1:5 with lines lw 2.5 dt 2 lc rgb '#c03020' title 'BSR'\n";
    written.push_back(dir + "/compare_ke.png");
    render_png(written.back(), s, 1000, 600);
  }
  return written;
}

std::string comparison_summary(const Comparison& r) {
  const double d = r.setup.params.diameter;
  std::string t = "compare: DEM " + std::to_string(r.dem.steps) + " steps; BSR " + std::string(to_string(r.bsr.status)) +
                  ": " + r.bsr.message + "\n";
  t += "  scheme " + to_string(r.setup.scheme) + ", closure " +
       (r.setup.scheme == BsrScheme::lagrangian ? bsr::lagrangian::to_string(r.setup.lparams.closure) : std::string("kernel")) +
       (r.setup.scheme == BsrScheme::lagrangian ? ", " + std::to_string(r.setup.lparams.cells_per_sphere) + " cells per sphere"
                                             : ", " + std::to_string(r.setup.params.cells_per_radius) + " cells per radius") +
       ", m0 " + m0_source(r) + "\n";
  t += "  m0 = " + format_double(r.setup.params.m0) + ", max S / d = " + format_double(r.max_separation / d) +
       " at t = " + format_double(r.time_of_max) + " s, misfit (RMS / d) = " + format_double(r.misfit) + "\n";
  t += "  KE/KE_max: max |difference| " + format_double(r.ke_max_difference) + ", RMS " + format_double(r.ke_rms_difference) + "\n";
  if (r.fit.status != Status::not_run)
    t += "  fit: " + std::string(to_string(r.fit.status)) + ": " + r.fit.message + "; m0 " + format_double(r.fit.m0_start) +
         " -> " + format_double(r.fit.m0) + ", misfit " + format_double(r.fit.misfit) + ", " +
         std::to_string(r.fit.iterations) + " Brent iterations, " + std::to_string(r.fit.evaluated_m0.size()) +
         " evaluations\n";
  return t;
}

RunReport run_compare(const CompareOptions& o) {
  const dem::DemCase c = load_case(o.source);
  if (o.plot) require_gnuplot();
  check_output_directory(o.dir);
  const Comparison r = compare(c, o.options, o.fit);
  RunReport report;
  if (r.dem.status != Status::ok) {
    report.status = r.dem.status;
    report.message = "error: DEM run: " + r.dem.message + "; nothing written";
    return report;
  }
  report.text = comparison_summary(r);
  Provenance p{"compare", o.command_line, {}, {}};
  describe_bsr(c, r.setup, r.bsr, p);
  detail::write_set(
      report, o.dir, comparison_files(), [&](OutputSet& set) { write_comparison(c, r, p, set); }, o.plot,
      [&] { return plot_comparison(c, r, o.dir); });
  report.status = r.bsr.status;
  if (r.bsr.status != Status::ok) report.message = "error: BSR run: " + r.bsr.message;
  return report;
}

}  // namespace tapdyn::app
