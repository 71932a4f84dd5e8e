// SPDX-License-Identifier: MIT
#include "tapdyn/app/continuation.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/app/sweep.hpp"
#include "common.hpp"

namespace tapdyn::app {

using namespace detail;

namespace {

using maps::AnyMap;




std::string multiplier_columns_text(const Eigen::VectorXcd& mu) {
  std::string s;
  for (int i = 0; i < mu.size(); ++i) s += " " + format_double(std::abs(mu(i))) + " " + format_double(std::arg(mu(i)));
  return s;
}

/// The catalogue map as a one-parameter family in `param` (a field of the map), fast enough
/// for the corrector: a copy of the base map with one field changed.
template <class M>
struct Family {
  AnyMap base;
  std::string param;
  M operator()(double v) const {
    AnyMap a = base;
    *maps::parameter_field(a, param) = v;
    return std::get<M>(a);
  }
};

/// The system line and the parameters (all but `skip`) of map `system` with `sets`; its entry.
const SystemInfo& describe_map(const std::string& system, const std::vector<Assignment>& sets, Provenance& p,
                               const std::string& skip = "") {
  const AnyMap any = maps::make_map(system, sets);
  const auto& entry = maps::info(any);
  add_system_line(entry, p);
  for (const auto& a : maps::parameters(any))
    if (a.name != skip) p.add("parameter " + a.name, a.value);
  return entry;
}

template <class M>
concept has_physical = requires(typename M::Physical p) { M::from_physical(p); };

/// The catalogue map as a one-parameter family in one of its *physical* parameters (com-map's
/// a in m, N, e, ...): the physical parameters of `sets` over the defaults, `param` set to v,
/// then the map's published conversion M::from_physical (for com-map gamma = 2 omega^2 a (1 + e) N / g,
/// Blackmore et al., Physica D 273-274, 14 (2014)). Unchecked inside the family: the corrector's
/// difference steps may leave the interval by a hair (the endpoints are checked by validate).
template <class M>
struct PhysicalFamily {
  typename M::Physical base;
  std::string param;
  M operator()(double v) const {
    typename M::Physical p = base;
    M::visit_physical(p, [&](const ParameterSpec& spec, double& field) {
      if (spec.name == param) field = v;
    });
    return M::from_physical(p);
  }
};

/// Unit of the continued parameter from the catalogue ("m" for com-map's a, "cm" for a_cm).
std::string param_unit(const ContinueConfig& c) {
  const ParameterInfo* p = maps::find_map(c.system).find_parameter(c.param);
  return p ? p->units : std::string("1");
}

/// The map's own parameters at continued value v (for a physical parameter: the conversion's result).
std::string own_parameters_at(const ContinueConfig& c, double v) {
  std::vector<Assignment> at = c.sets;
  at.push_back({c.param, v});
  std::string s;
  for (const auto& a : maps::parameters(maps::make_map(c.system, at))) s += (s.empty() ? "" : ", ") + a.name + " = " + format_double(a.value);
  return s;
}

bool is_physical(const ContinueConfig& c) {
  AnyMap m = maps::make_map(c.system, c.sets);
  const auto& entry = maps::info(m);
  if (maps::parameter_field(m, c.param)) return false;
  for (const auto& p : entry.physical)
    if (p.name == c.param) return true;
  return false;
}

}  // namespace

void validate(const PeriodicConfig& c) {
  const auto m = maps::make_map(c.system, c.sets);
  for (const auto& ic : c.ics) maps::info(m).check_ic(ic);
  if (c.seeds < 0) throw InvalidArgument("--seeds = " + std::to_string(c.seeds) + "; must be >= 0");
  if (c.ics.empty() && c.seeds == 0) throw InvalidArgument("give --ic X,Y (repeatable) or --seeds N (random seeds)");
  analysis::validate(c.options);
}

PeriodicRun find_orbits(const PeriodicConfig& c) {
  validate(c);
  const AnyMap any = maps::make_map(c.system, c.sets);
  const auto& entry = maps::info(any);
  PeriodicRun run;
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        using State = typename M::State;
        std::vector<State> seeds;
        for (const auto& ic : c.ics) seeds.push_back(to_state<State>(ic));
        for (int j = 0; j < c.seeds; ++j) {
          seeds.push_back(random_in_box<State>(entry, splitmix64(c.seed ^ splitmix64(static_cast<std::uint64_t>(j)))));
        }
        run.seeds_tried = static_cast<int>(seeds.size());
        for (const auto& s : seeds) run.converged += analysis::periodic_orbit(m, s, c.options).status == Status::ok;
        for (const auto& o : analysis::periodic_orbits(m, seeds, c.options)) {
          FoundOrbit f;
          for (const auto& p : o.points) f.points.emplace_back(p);
          f.period = o.period;
          f.multipliers = o.multipliers;
          f.stability = o.stability;
          f.residual = o.residual;
          run.orbits.push_back(std::move(f));
        }
      },
      any);
  return run;
}

void write_orbits(const PeriodicConfig& c, const PeriodicRun& r, Provenance p, AtomicFile& out) {
  const auto& entry = describe_map(c.system, c.sets, p);
  p.add("period", static_cast<long long>(c.options.period));
  p.add("seeds", static_cast<long long>(c.seeds));
  p.add("seed", static_cast<long long>(c.seed));
  for (std::size_t i = 0; i < c.ics.size(); ++i) {
    std::string t;
    for (std::size_t j = 0; j < c.ics[i].size(); ++j) t += (j ? "," : "") + format_double(c.ics[i][j]);
    p.add("ic " + std::to_string(i), t);
  }
  p.add("tolerance", c.options.tolerance);
  p.note("method: Newton on F^p(x) = x; orbits of minimal period p, deduplicated (one orbit = one set of p points)");
  p.note("stability codes: 0 sink, 1 source, 2 saddle, 3 neutral (|mu| = 1 within unit_circle_tol)");
  std::vector<std::string> cols{"orbit", "k"};
  cols.insert(cols.end(), entry.variables.begin(), entry.variables.end());
  cols.insert(cols.end(), {"period", "stability", "residual"});
  for (std::size_t i = 1; i <= entry.variables.size(); ++i) {
    cols.push_back("mod_" + std::to_string(i));
    cols.push_back("arg_" + std::to_string(i));
  }
  std::string s = table_header(p, cols);
  for (std::size_t o = 0; o < r.orbits.size(); ++o) {
    const auto& f = r.orbits[o];
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      s += std::to_string(o) + " " + std::to_string(k);
      for (int i = 0; i < f.points[k].size(); ++i) s += " " + format_double(f.points[k](i));
      s += " " + std::to_string(f.period) + " " + std::to_string(static_cast<int>(f.stability)) + " " +
           format_double(f.residual) + multiplier_columns_text(f.multipliers) + "\n";
    }
  }
  out.write(s);
}

std::string orbits_report(const PeriodicConfig& c, const PeriodicRun& r) {
  std::string s = c.system + ": " + std::to_string(r.orbits.size()) + " distinct orbit(s) of minimal period " +
                  std::to_string(c.options.period) + " from " + std::to_string(r.seeds_tried) + " seed(s) (" +
                  std::to_string(r.converged) + " converged)\n";
  for (std::size_t o = 0; o < r.orbits.size(); ++o) {
    const auto& f = r.orbits[o];
    s += "  orbit " + std::to_string(o) + ": " + std::string(analysis::to_string(f.stability)) + ", x0 = (";
    for (int i = 0; i < f.points[0].size(); ++i) s += (i ? ", " : "") + format_double(f.points[0](i));
    s += "), multipliers";
    for (int i = 0; i < f.multipliers.size(); ++i) {
      const auto m = f.multipliers(i);
      char buf[80];
      if (std::abs(m.imag()) > 0) std::snprintf(buf, sizeof buf, " %.10g%+.10gi", m.real(), m.imag());
      else std::snprintf(buf, sizeof buf, " %.10g", m.real());
      s += buf;
    }
    char res[40];
    std::snprintf(res, sizeof res, ", residual %.2g\n", f.residual);
    s += res;
  }
  return s;
}

void validate(const ContinueConfig& c) {
  AnyMap m = maps::make_map(c.system, c.sets);
  const auto& entry = maps::info(m);
  if (!maps::parameter_field(m, c.param) && !maps::has_parameter(entry, c.param))
    (void)maps::make_map(c.system, std::vector<Assignment>{{c.param, 0.0}});  // names the known parameters
  for (const auto& s : c.sets)
    if (s.name == c.param) throw InvalidArgument("parameter '" + c.param + "' is both continued (--param) and fixed (--set)");
  if (!(c.from < c.to)) {
    throw InvalidArgument("--param " + c.param + "=" + format_double(c.from) + ":" + format_double(c.to) +
                          "; FROM must be < TO");
  }
  if (!(c.start >= c.from && c.start <= c.to)) {
    throw InvalidArgument("--start " + format_double(c.start) + " is outside the interval [" + format_double(c.from) +
                          ", " + format_double(c.to) + "]");
  }
  // The endpoints with the fixed parameters: a physical parameter cannot be mixed with the map's own
  // (make_map names both), and every value, converted ones too, is checked against its interval.
  for (double v : {c.from, c.to}) {
    std::vector<Assignment> at = c.sets;
    at.push_back({c.param, v});
    (void)maps::make_map(c.system, at);
  }
  if (!c.ic.empty()) entry.check_ic(c.ic);
  analysis::validate(c.options);
}

ContinueRun run_continuation(const ContinueConfig& c) {
  validate(c);
  const AnyMap base = maps::make_map(c.system, c.sets);
  const auto& entry = maps::info(base);
  const std::vector<double>& ic = c.ic.empty() ? entry.default_ic : c.ic;
  const bool physical = is_physical(c);
  ContinueRun run;
  std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        const auto x0 = to_state<typename M::State>(ic);
        std::vector<int> dirs{c.options.direction};
        if (c.both_directions) dirs.push_back(-c.options.direction);
        auto follow = [&](const auto& fam) {
          for (int dir : dirs) {
            analysis::ContinuationOptions o = c.options;
            o.direction = dir;
            run.results.push_back(analysis::continue_orbit(fam, x0, c.start, c.from, c.to, o));
          }
        };
        if constexpr (has_physical<M>) {
          if (physical) {
            PhysicalFamily<M> fam{{}, c.param};
            M::visit_physical(fam.base, [&](const ParameterSpec& spec, double& field) {
              for (const auto& a : c.sets)
                if (a.name == spec.name) field = a.value;
            });
            follow(fam);
            return;
          }
        }
        follow(Family<M>{base, c.param});
      },
      base);
  return run;
}

void write_branches(const ContinueConfig& c, const ContinueRun& r, Provenance p, AtomicFile& out) {
  const AnyMap base = maps::make_map(c.system, c.sets);
  const auto& entry = maps::info(base);
  add_system_line(entry, p);
  const bool physical = is_physical(c);
  if (physical) {
    for (const auto& a : c.sets) p.add("physical " + a.name, a.value);
    p.add("conversion", "ComMap::from_physical: rho = e, P = omega T, gamma = 2 omega^2 a (1 + e) N / g "
                        "(Blackmore, Rosato, Tricoche, Urban & Zou, Physica D 273-274, 14 (2014))");
    p.add("map parameters at FROM", own_parameters_at(c, c.from));
    p.add("map parameters at TO", own_parameters_at(c, c.to));
  } else {
    for (const auto& a : maps::parameters(base))
      if (a.name != c.param) p.add("parameter " + a.name, a.value);
  }
  p.add("param " + c.param, format_double(c.from) + ":" + format_double(c.to) + " (" + param_unit(c) +
                                (physical ? ", physical" : "") + ")");
  p.add("start", c.start);
  std::string ic;
  const auto& icv = c.ic.empty() ? entry.default_ic : c.ic;
  for (std::size_t j = 0; j < icv.size(); ++j) ic += (j ? "," : "") + format_double(icv[j]);
  p.add("ic", ic + (c.ic.empty() ? " (default)" : ""));
  p.add("directions", std::string(c.both_directions ? "both" : (c.options.direction > 0 ? "up" : "down")));
  describe_options("", c.options, p);
  p.note("method: pseudo-arclength continuation (Keller 1977); test functions dmu/ds (LP), det(M + I) (PD),");
  p.note("  prod_{i<j}(mu_i mu_j - 1) with a complex pair (NS), smooth-piece labels (BC); Kuznetsov (2004) ch. 10");
  p.note("stability codes: 0 sink, 1 source, 2 saddle, 3 neutral; event: LP fold, PD flip, NS Neimark-Sacker, "
         "BC border collision, '-' none");
  for (const auto& res : r.results)
    for (std::size_t b = 0; b < res.branches.size(); ++b)
      p.note("branch " + std::to_string(b) + " (period " + std::to_string(res.branches[b].period) + "): " +
             std::string(to_string(res.branches[b].status)) + ", " + res.branches[b].message);
  std::vector<std::string> cols{"branch", "period", c.param};
  cols.insert(cols.end(), entry.variables.begin(), entry.variables.end());
  for (std::size_t i = 1; i <= entry.variables.size(); ++i) {
    cols.push_back("mod_" + std::to_string(i));
    cols.push_back("arg_" + std::to_string(i));
  }
  cols.insert(cols.end(), {"stability", "event"});
  std::string s = table_header(p, cols);
  int offset = 0;
  for (const auto& res : r.results) {
    for (std::size_t b = 0; b < res.branches.size(); ++b) {
      for (const auto& bp : res.branches[b].points) {
        s += std::to_string(offset + static_cast<int>(b)) + " " + std::to_string(res.branches[b].period) + " " +
             format_double(bp.parameter);
        for (int i = 0; i < bp.x.size(); ++i) s += " " + format_double(bp.x(i));
        s += multiplier_columns_text(bp.multipliers) + " " + std::to_string(static_cast<int>(bp.stability)) + " " +
             (bp.event >= 0 ? std::string(to_string(res.events[static_cast<std::size_t>(bp.event)].type)) : "-") + "\n";
      }
      s += "\n";  // blank line between branches (gnuplot draws them as separate curves)
    }
    offset += static_cast<int>(res.branches.size());
  }
  out.write(s);
}

std::string continuation_report(const ContinueConfig& c, const ContinueRun& r) {
  std::string s;
  for (const auto& res : r.results) {
    if (res.branches.empty()) {
      s += "no branch: " + res.message + "\n";
      continue;
    }
    const std::string unit = param_unit(c);
    const bool physical = is_physical(c);
    s += "events (" + c.param + " in " + unit + ", located to locate_tolerance in arclength):\n";
    for (const auto& e : res.events) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "  %s  period %-4d %s = %.12g %s  x0 = (", std::string(to_string(e.type)).c_str(),
                    e.period, c.param.c_str(), e.parameter, unit.c_str());
      s += buf;
      for (int i = 0; i < e.point.size(); ++i) s += (i ? ", " : "") + format_double(e.point(i));
      s += ")";
      if (physical) s += "  [" + own_parameters_at(c, e.parameter) + "]";
      s += "\n";
    }
    if (res.cascade.size() >= 2) {
      s += "period-doubling cascade:\n";
      for (std::size_t k = 0; k < res.cascade.size(); ++k) {
        char buf[120];
        std::snprintf(buf, sizeof buf, "  flip %zu  %s = %.12g %s", k + 1, c.param.c_str(), res.cascade[k],
                      param_unit(c).c_str());
        s += buf;
        if (k >= 2) {
          std::snprintf(buf, sizeof buf, "   delta = %.8f", res.feigenbaum[k - 2]);
          s += buf;
        }
        s += "\n";
      }
    }
    if (res.status != Status::ok) s += "status " + std::string(to_string(res.status)) + ": " + res.message + "\n";
  }
  return s;
}

void plot_branches(const ContinueConfig& c, const std::string& branch_file, const std::string& png, int variable) {
  const auto& entry = maps::find_map(c.system);
  const int d = static_cast<int>(entry.variables.size());
  const int var = variable >= 0 ? variable : entry.plot_variable;
  // Orbit diagram of the same interval underneath, followed from the continuation's initial
  // condition with warm starts: upwards from the start value, and downwards from it.
  const std::string sweep_file = png + ".sweep.tmp." + std::to_string(::getpid());
  const std::string sweep_file2 = sweep_file + "2";
  auto sweep = [&](double a, double b, bool descending, const std::string& file) {
    SweepConfig sc;
    sc.system = c.system;
    sc.sets = c.sets;
    const long long n = std::max(2LL, static_cast<long long>(400.0 * (b - a) / (c.to - c.from)));
    sc.param = ParamRange{c.param, a, b, b > a ? n : 1, GridScale::linear};
    sc.ics = {c.ic.empty() ? entry.default_ic : c.ic};
    sc.warm_start = true;
    sc.descending = descending;
    sc.orbit = {.transient = 2000, .record = 200};
    AtomicFile out(file);
    run_sweep(sc, Provenance{"sweep", "(under tapdyn continue --plot)", {}, {}}, out, nullptr, false);
    out.commit();
  };
  sweep(c.start, c.to, false, sweep_file);
  sweep(c.from, c.start, true, sweep_file2);
  const std::string xcol = "3", ycol = std::to_string(4 + var);
  const std::string stab = std::to_string(4 + 3 * d), ev = std::to_string(5 + 3 * d);
  std::string s;
  s += "set title " + gnuplot_quote(entry.name + ": branch of periodic orbits over the orbit diagram") + "\n";
  s += "set xlabel " + gnuplot_quote(c.param) + "\nset ylabel " + gnuplot_quote(entry.variables[static_cast<std::size_t>(var)]) + "\n";
  s += "set key outside right\n";
  s += "plot " + gnuplot_quote(sweep_file) + " using 1:" + std::to_string(4 + var) +
       " with dots lc rgb '#a0a0a0' title 'orbit diagram', \\\n";
  s += "  " + gnuplot_quote(sweep_file2) + " using 1:" + std::to_string(4 + var) +
       " with dots lc rgb '#a0a0a0' notitle, \\\n";
  s += "  " + gnuplot_quote(branch_file) + " using " + xcol + ":(column(" + stab + ") == 0 || strcol(" + ev + ") ne '-' ? column(" + ycol +
       ") : NaN) with lines lw 2 lc rgb '#1f4fb0' title 'stable', \\\n";
  s += "  '' using " + xcol + ":(column(" + stab + ") != 0 || strcol(" + ev + ") ne '-' ? column(" + ycol +
       ") : NaN) with lines lw 1.5 dt 2 lc rgb '#b02020' title 'unstable', \\\n";
  s += "  '' using " + xcol + ":(strcol(" + ev + ") ne '-' ? column(" + ycol +
       ") : NaN) with points pt 7 ps 1.2 lc rgb 'black' title 'events', \\\n";
  s += "  '' using " + xcol + ":(strcol(" + ev + ") ne '-' ? column(" + ycol + ") : NaN):(strcol(" + ev +
       ")) with labels offset 0,1 notitle\n";
  try {
    render_png(png, s, 1200, 750);
  } catch (...) {
    std::remove(sweep_file.c_str());
    std::remove(sweep_file2.c_str());
    throw;
  }
  std::remove(sweep_file.c_str());
  std::remove(sweep_file2.c_str());
}

}  // namespace tapdyn::app
