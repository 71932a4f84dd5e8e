// SPDX-License-Identifier: MIT
#include "tapdyn/app/validate.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <type_traits>

#include "ordered_parallel.hpp"
#include "tapdyn/analysis/continuation.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/units.hpp"
#include "tapdyn/core/wrap.hpp"
#include "tapdyn/app/dem_run.hpp"
#include "tapdyn/app/fit.hpp"

namespace tapdyn::app {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

template <class M>
inline constexpr bool is_model =
    std::is_same_v<M, maps::ComMap> || std::is_same_v<M, maps::HolmesMap> || std::is_same_v<M, maps::TappedBallMap> ||
    std::is_same_v<M, maps::TappedBallTwoRestitutionMap>;
template <class M>
inline constexpr bool is_tapped = std::is_same_v<M, maps::TappedBallMap> || std::is_same_v<M, maps::TappedBallTwoRestitutionMap>;

dem::DemCase at_value(const dem::DemCase& base, const std::string& key, double v) {
  dem::DemCase c = base;
  set_case_key(c, key, v);
  return c;
}

/// The case with the validation's run settings: the time-step rule's trial over the first taps.
dem::DemCase run_case(const ValidateConfig& c) {
  dem::DemCase k = c.base;
  if (c.trial_taps > 0 && k.trial_duration <= 0.0)
    k.trial_duration = k.tap_start + static_cast<double>(c.trial_taps) / k.frequency;
  return k;
}

/// Section vector of a model state for period detection: circle coordinates as (cos, sin), so that a
/// point near the seam θ ≈ 0 ≡ P compares as close.
template <class M>
Eigen::VectorXd model_section(const M& m, const state_t<M>& x) {
  const state_t<M> per = periods_of(m);
  std::vector<double> v;
  for (int i = 0; i < x.size(); ++i) {
    if (per(i) > 0) {
      v.push_back(std::cos(2 * std::numbers::pi * x(i) / per(i)));
      v.push_back(std::sin(2 * std::numbers::pi * x(i) / per(i)));
    } else {
      v.push_back(x(i));
    }
  }
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Smallest period p <= max_period of the last repeats·p pairs agreeing to tol·(1 + |x_i|) (absolute
/// near 0: a map's fixed point with a component at 0, such as the com-map's (pi/2, 0), carries
/// round-off of 1e-16 there, which a purely relative test would take as aperiodic); 0 if none.
int model_period(const std::vector<Eigen::VectorXd>& xs, const analysis::SequencePeriodOptions& o, double tol) {
  const auto m = static_cast<long long>(xs.size());
  for (int p = 1; p <= o.max_period; ++p) {
    const long long first = m - p - static_cast<long long>(o.repeats) * p;
    if (first < 0) return 0;
    bool ok = true;
    for (long long n = first; n < m - p && ok; ++n) {
      const auto& a = xs[static_cast<std::size_t>(n)];
      const auto& b = xs[static_cast<std::size_t>(n + p)];
      for (Eigen::Index i = 0; i < a.size() && ok; ++i) ok = std::abs(b(i) - a(i)) <= tol * (1.0 + std::abs(a(i)));
    }
    if (ok) return p;
  }
  return 0;
}

/// Phase frequency and effective gravity (cm/s^2) of the phase-velocity maps.
struct PhaseUnits {
  double omega = 0.0, g = 0.0;
};
PhaseUnits phase_units(const std::string& model, const dem::DemCase& c) {
  if (model == "com-map") return {std::numbers::pi / c.tap_duration, c.gravity / static_cast<double>(c.n_spheres)};
  return {2 * std::numbers::pi * c.frequency, c.gravity};
}

template <class M>
double rise_of(const M& m, const std::string& model, const dem::DemCase& c, const state_t<M>& x) {
  if constexpr (is_tapped<M>) {
    const maps::TapBallEvents ev = m.events(x);
    return ev.took_off ? ev.y_apex : 0.0;
  } else {
    const PhaseUnits u = phase_units(model, c);
    const double v = x(1);
    return v > 0 ? v * v * u.g / (8 * u.omega * u.omega) : 0.0;
  }
}

/// The model state of DEM tap s (see ModelValidation::prediction_rms, docs/validation.md); false if none.
template <class M>
bool state_from_dem(const std::string& model, const dem::DemCase& c, const dem::TapSection& s, double rest, state_t<M>& x) {
  if constexpr (is_tapped<M>) {
    x(0) = std::max(0.0, s.com_y_start - rest);
    x(1) = s.com_v_start;
    return true;
  } else {
    if (!s.took_off) return false;
    const PhaseUnits u = phase_units(model, c);
    x(0) = u.omega * (s.t_takeoff - s.t_start);
    x(1) = 2 * u.omega * s.v_takeoff / u.g;
    return true;
  }
}

/// The DEM's observable: the apex of the tap's flight above the column's rest height (0 without a take-off).
double dem_rise(const dem::TapSection& s, double rest) { return s.took_off ? s.com_y_apex - rest : 0.0; }

/// The DEM run's period on physical scales: the section vector divided by (d, aπ/τ, d, aπ/τ, 1, aπ/τ)
/// and compared as model_period does (tolerance · (1 + |x|)): a settled column's start velocity jitters
/// by ~0.03 cm/s about 0, which a test relative to each component's own size takes as aperiodic.
int dem_period(const DemColumnResult& r, const dem::DemCase& c, long long transient, const analysis::SequencePeriodOptions& o) {
  if (r.status != Status::ok) return 0;
  const double u = std::max(c.amplitude * std::numbers::pi / c.tap_duration, 1e-300), len = c.diameter;
  Eigen::VectorXd scale(6);
  scale << len, u, len, u, 1.0, u;
  std::vector<Eigen::VectorXd> xs;
  for (const auto& s : r.taps)
    if (s.tap >= transient) xs.push_back(section_vector(s).cwiseQuotient(scale));
  return model_period(xs, o, o.tolerance);
}

/// Runs the DEM at each value in parallel (one run per value, results in value order: independent of
/// the thread count).
std::vector<DemColumnResult> dem_batch(const ValidateConfig& c, const std::vector<double>& values, long long taps,
                                       double v0_shift) {
  const dem::DemCase base = run_case(c);
  std::vector<DemColumnResult> out(values.size());
  const int nt = detail::nthreads(c.threads);
  const long long n = static_cast<long long>(values.size());
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1)
  for (long long k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const dem::DemCase kc = at_value(base, c.param.name, values[i]);
    const long long tr = c.transient < taps ? c.transient : 0;
    out[i] = run_dem_column(kc, taps, tr, c.period, v0_shift);
    out[i].period = dem_period(out[i], kc, tr, c.period);
  }
  return out;
}

void tally(DemValidation& d, const std::vector<DemColumnResult>& rs) {
  for (const auto& r : rs) {
    d.steps += r.steps;
    d.particle_steps += r.steps * r.n_spheres;
    d.compute_seconds += r.wall_seconds;
    ++d.dem_runs;
  }
}

/// Model orbit from its IC: period and rises after model_transient; the last state (for continuation).
template <class M>
struct ModelOrbit {
  int period = 0;
  std::vector<double> rises;
  state_t<M> last;
  bool finite = true;
};
template <class M>
ModelOrbit<M> model_orbit(const M& m, const std::string& model, const dem::DemCase& c, const ValidateConfig& cfg,
                          const std::vector<double>& ic) {
  ModelOrbit<M> o;
  state_t<M> x;
  for (int i = 0; i < x.size(); ++i) x(i) = ic[static_cast<std::size_t>(i)];
  for (long long k = 0; k < cfg.model_transient && o.finite; ++k) {
    x = m(x);
    o.finite = x.allFinite();
  }
  const long long record = cfg.taps - cfg.transient;
  std::vector<Eigen::VectorXd> xs;
  for (long long k = 0; k < record && o.finite; ++k) {
    o.rises.push_back(rise_of(m, model, c, x));
    xs.push_back(model_section(m, x));
    x = m(x);
    o.finite = x.allFinite();
  }
  o.last = x;
  if (o.finite) o.period = model_period(xs, cfg.period, cfg.model_period_tolerance);
  return o;
}

std::string describe_model(const maps::AnyMap& m) {
  std::string s;
  for (const auto& a : maps::parameters(m)) s += (s.empty() ? "" : ", ") + a.name + " = " + format_double(a.value);
  return s;
}

/// The model's part of the chain, on its concrete type.
template <class M>
void model_chain(const ValidateConfig& c, const DemValidation& d, ModelValidation& mv,
                 const std::function<maps::AnyMap(const dem::DemCase&)>& make) {
  const std::string name = maps::info(make(c.base)).name;
  const auto map_at = [&](double v) { return std::get<M>(make(at_value(c.base, c.param.name, v))); };
  const SystemInfo& entry = maps::find_map(name);
  const std::vector<double>& ic = entry.default_ic;
  std::vector<state_t<M>> lasts;
  for (double v : d.values) {
    const dem::DemCase kc = at_value(c.base, c.param.name, v);
    const ModelOrbit<M> o = model_orbit(map_at(v), name, kc, c, ic);
    mv.periods.push_back(o.period);
    mv.rises.push_back(o.rises);
    lasts.push_back(o.last);
  }
  mv.bracket = first_flip_bracket(d.values, mv.periods);
  // No flip on the DEM's grid: look on a wider log grid (maps are cheap), from FROM/100 to 3 TO.
  std::vector<double> ext_values;
  std::vector<state_t<M>> ext_lasts;
  if (!mv.bracket.found && c.param.from > 0) {
    const ParamRange wide{c.param.name, c.param.from / 100, 3 * c.param.to, 61, GridScale::log};
    std::vector<int> ps;
    for (long long k = 0; k < wide.count; ++k) {
      const double v = wide.value(k);
      const ModelOrbit<M> o = model_orbit(map_at(v), name, at_value(c.base, c.param.name, v), c, entry.default_ic);
      ext_values.push_back(v);
      ps.push_back(o.period);
      ext_lasts.push_back(o.last);
    }
    mv.bracket = first_flip_bracket(ext_values, ps);
    if (mv.bracket.found) mv.outside = true;
  }
  const std::vector<double>& bvalues = ext_values.empty() ? d.values : ext_values;
  const std::vector<state_t<M>>& blasts = ext_values.empty() ? lasts : ext_lasts;

  // Flip: continuation of the fixed point from the last period-1 grid value, checked against (and
  // replaced by, where it fails) bisection on the model's period.
  if (mv.bracket.found) {
    const auto periods = [&](const std::vector<double>& vs) {
      std::vector<int> ps;
      for (double v : vs) ps.push_back(model_orbit(map_at(v), name, at_value(c.base, c.param.name, v), c, ic).period);
      return ps;
    };
    const FlipRefinement bis = refine_flip(periods, mv.bracket.lower, mv.bracket.upper, c.flip_tolerance * 0.1, 3, 8);
    std::size_t i0 = 0;
    while (bvalues[i0] != mv.bracket.lower) ++i0;
    std::string why;
    double cont = nan;
    try {
      analysis::ContinuationOptions o;
      o.step = 1e-3;
      o.max_points = 4000;
      const auto res = analysis::continue_orbit(map_at, blasts[i0], mv.bracket.lower, mv.bracket.lower, bvalues.back(), o);
      for (const auto& e : res.events) {
        if (e.parameter <= mv.bracket.lower) continue;
        if (e.type == analysis::EventType::flip) {
          cont = e.parameter;
        } else {
          why = std::string(to_string(e.type)) + " at " + format_double(e.parameter) + " before any flip (the map is "
                "piecewise smooth: its fixed point changes piece there)";
        }
        break;
      }
      if (std::isnan(cont) && why.empty()) why = "no flip on the branch (" + std::string(to_string(res.status)) + ": " + res.message + ")";
      if constexpr (is_tapped<M>)
        if (std::isnan(cont) && blasts[i0].cwiseAbs().maxCoeff() == 0.0)
          why = "the fixed point is the ball at rest at the tap's start, (0, 0), on the edge h = 0 of the map's domain (h < 0 "
                "has no image), where the central-difference Jacobian is undefined";
    } catch (const std::exception& ex) {
      why = std::string("continuation failed: ") + ex.what();
    }
    const double width = std::max(bis.upper - bis.lower, c.flip_tolerance * bis.upper);
    if (!std::isnan(cont) && std::abs(cont - bis.estimate()) <= 2 * width + (mv.bracket.upper - mv.bracket.lower) * 1e-3) {
      mv.flip = cont;
      mv.flip_method = "continuation (PD of the fixed point; bisection on the period agrees: " + format_double(bis.estimate()) + ")";
    } else {
      mv.flip = bis.estimate();
      mv.flip_method = "bisection on the period (" + std::to_string(bis.evaluations) + " orbits; continuation: " +
                       (std::isnan(cont) ? why : "PD at " + format_double(cont) + ", outside the period bracket") + ")";
    }
    mv.flip_found = true;
  }

  // One-step prediction of the rise on held-back DEM taps.
  double se = 0.0, sd = 0.0;
  for (std::size_t k = 0; k < d.values.size(); ++k) {
    const DemColumnResult& r = d.runs[k];
    if (r.status != Status::ok || r.taps.empty()) continue;
    const dem::DemCase kc = at_value(c.base, c.param.name, d.values[k]);
    const M m = map_at(d.values[k]);
    const double rest = r.taps.front().com_y_start;
    const auto n = static_cast<long long>(r.taps.size());
    const long long first = c.transient + static_cast<long long>(std::floor((1.0 - c.holdout) * static_cast<double>(n - c.transient)));
    for (long long j = std::max(first, c.transient); j + 1 < n; ++j) {
      state_t<M> x;
      if (!state_from_dem<M>(name, kc, r.taps[static_cast<std::size_t>(j)], rest, x)) continue;
      const state_t<M> y = m(x);
      if (!y.allFinite()) continue;
      const double pred = rise_of(m, name, kc, y), obs = dem_rise(r.taps[static_cast<std::size_t>(j + 1)], rest);
      se += (pred - obs) * (pred - obs);
      sd += obs * obs;
      ++mv.predicted;
    }
  }
  if (mv.predicted > 0) {
    mv.prediction_rms = std::sqrt(se / static_cast<double>(mv.predicted));
    mv.prediction_relative = sd > 0 ? std::sqrt(se / sd) : nan;
  }

  // λ1 at the divergence values, from the orbit after the transient.
  for (double v : d.divergence_values) {
    std::size_t k = 0;
    while (d.values[k] != v) ++k;
    const M m = map_at(v);
    analysis::LyapunovOptions lo;
    lo.iterations = 2000;
    lo.transient = 100;
    lo.exponents = 1;
    lo.blocks = 10;
    if constexpr (is_tapped<M>) {
      if (lasts[k].cwiseAbs().maxCoeff() == 0.0) {
        // At rest at every tap start: every nearby state (h >= 0) comes to rest within the period too.
        mv.lambda1.push_back(-std::numeric_limits<double>::infinity());
        if (mv.lambda_note.empty()) mv.lambda_note = "−∞ (superattracting) where the ball is at rest at every tap's start (nearby states come to rest too)";
        continue;
      }
    }
    const auto res = analysis::lyapunov_spectrum(m, lasts[k], lo);
    if (res.status == Status::ok) {
      mv.lambda1.push_back(res.exponents(0));
    } else {
      mv.lambda1.push_back(nan);
      if (mv.lambda_note.empty()) mv.lambda_note = "at " + format_double(v) + ": " + res.message;
    }
  }
}

/// Least-squares slope of ln d_n (per tap) before saturation; nan if fewer than 5 usable taps.
double divergence_rate(const std::vector<dem::TapSection>& a, const std::vector<dem::TapSection>& b, long long taps,
                       const dem::DemCase& c, std::string& note) {
  const std::size_t n = std::min({a.size(), b.size(), static_cast<std::size_t>(std::max(0LL, taps - 1))});
  std::vector<Eigen::VectorXd> xa, xb;
  for (std::size_t k = 0; k < n; ++k) {
    xa.push_back(section_vector(a[k]));
    xb.push_back(section_vector(b[k]));
  }
  if (xa.empty()) {
    note = "no taps";
    return nan;
  }
  // Physical scales of the section vector (com_y_start, com_v_start, rise, v_takeoff, phase_impact, v_impact):
  // heights by the sphere diameter, velocities by the floor's jump speed a pi / tau, the phase by 1.
  const double u = std::max(c.amplitude * std::numbers::pi / c.tap_duration, 1e-300), len = c.diameter;
  Eigen::VectorXd scale(6);
  scale << len, u, len, u, 1.0, u;
  std::vector<double> ns, ls;
  double first = nan, last = nan;
  for (std::size_t k = 0; k < n; ++k) {
    const double dk = ((xa[k] - xb[k]).cwiseAbs().cwiseQuotient(scale)).maxCoeff();
    if (k == 0) first = dk;
    last = dk;
    if (dk > 0.1) break;  // saturated: the pair has separated to the attractor's size
    if (dk > 0) {
      ns.push_back(static_cast<double>(k));
      ls.push_back(std::log(dk));
    }
  }
  note = "d_0 = " + format_double(first) + ", d_end = " + format_double(last) + " over " + std::to_string(ns.size()) + " taps";
  if (ns.size() < 5) return nan;
  double mn = 0, ml = 0;
  for (std::size_t k = 0; k < ns.size(); ++k) {
    mn += ns[k];
    ml += ls[k];
  }
  mn /= static_cast<double>(ns.size());
  ml /= static_cast<double>(ns.size());
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < ns.size(); ++k) {
    sxy += (ns[k] - mn) * (ls[k] - ml);
    sxx += (ns[k] - mn) * (ns[k] - mn);
  }
  return sxy / sxx;
}

/// The fitted family: each fitted parameter as a factor of its physical counterpart (the published
/// conversion at the value; gamma/(2 omega^2 a (1 + e) N / g) for com-map), or as a value where it has
/// none; the median over the fitted grid values of the converged fits.
struct FittedFamily {
  std::string model;
  std::vector<std::string> names;
  std::vector<double> factor;
  std::vector<bool> scaled;
  int fits = 0, converged = 0;
  std::string note;
  maps::AnyMap operator()(const dem::DemCase& k, double landing_e) const {
    maps::AnyMap m = model_for_case(model, k, landing_e);
    const SystemInfo& entry = maps::info(m);
    for (std::size_t i = 0; i < names.size(); ++i) {
      double* f = maps::parameter_field(m, names[i]);
      if (!f) continue;
      double v = scaled[i] ? factor[i] * physical_counterpart(model, names[i], physical_of(k)) : factor[i];
      if (const ParameterInfo* pi = entry.find_parameter(names[i])) {
        // Keep the map's interval (a fitted restitution may come out a hair above 1).
        const double lo = pi->min_open ? std::nextafter(pi->min, pi->max) : pi->min;
        const double hi = pi->max_open ? std::nextafter(pi->max, pi->min) : pi->max;
        v = std::clamp(v, lo, hi);
      }
      *f = v;
    }
    return m;
  }
};

FittedFamily fit_family(const std::string& model, const ValidateConfig& c, const DemValidation& d) {
  FittedFamily fam;
  fam.model = model;
  std::vector<std::size_t> at;
  const auto n = static_cast<long long>(d.values.size());
  const long long nf = std::min<long long>(c.fit_values, n);
  for (long long j = 0; j < nf; ++j) at.push_back(static_cast<std::size_t>(nf == 1 ? n / 2 : j * (n - 1) / (nf - 1)));
  std::vector<FitResult> fits(at.size());
  std::vector<std::string> errors(at.size());
  const int nt = detail::nthreads(c.threads);
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1)
  for (long long jj = 0; jj < static_cast<long long>(at.size()); ++jj) {
    const auto j = static_cast<std::size_t>(jj);
    const std::size_t k = at[j];
    const DemColumnResult& r = d.runs[k];
    if (r.status != Status::ok) continue;
    const auto nt_taps = static_cast<long long>(r.taps.size());
    const long long end = c.transient + static_cast<long long>(std::floor((1.0 - c.holdout) * static_cast<double>(nt_taps - c.transient)));
    std::vector<dem::TapSection> part(r.taps.begin() + c.transient, r.taps.begin() + end);
    FitOptions o;
    o.physical = physical_of(at_value(c.base, c.param.name, d.values[k]));
    o.rest_height_cm = r.taps.front().com_y_start;
    try {
      fits[j] = fit_model(model, part, o);
    } catch (const std::exception& ex) {
      errors[j] = ex.what();
    }
  }
  std::vector<std::vector<double>> vals;
  for (std::size_t j = 0; j < fits.size(); ++j) {
    if (!errors[j].empty()) {
      if (fam.note.empty()) fam.note = "at " + format_double(d.values[at[j]]) + ": " + errors[j];
      continue;
    }
    if (fits[j].names.empty()) continue;
    ++fam.fits;
    if (fits[j].status != FitStatus::converged) {
      if (fam.note.empty()) fam.note = "at " + format_double(d.values[at[j]]) + ": " + std::string(to_string(fits[j].status)) + ", " + fits[j].message;
      continue;
    }
    ++fam.converged;
    if (fam.names.empty()) {
      fam.names = fits[j].names;
      vals.resize(fam.names.size());
      fam.scaled.assign(fam.names.size(), false);
    }
    const FitPhysical ph = physical_of(at_value(c.base, c.param.name, d.values[at[j]]));
    for (std::size_t i = 0; i < fam.names.size(); ++i) {
      const double cp = physical_counterpart(model, fam.names[i], ph);
      const bool sc = std::isfinite(cp) && cp != 0.0;
      fam.scaled[i] = sc;
      vals[i].push_back(sc ? fits[j].params[i] / cp : fits[j].params[i]);
    }
  }
  for (auto& v : vals) {
    std::sort(v.begin(), v.end());
    fam.factor.push_back(v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
  }
  return fam;
}

}  // namespace

ParamRange parse_case_range(const std::string& text, const std::string& what) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw InvalidArgument(what + " '" + text + "': expected KEY=FROM:TO:COUNT");
  const std::string key = text.substr(0, eq);
  // The key's declared unit, from the case key's documentation (core units: one table for the
  // case file, --set and this range); a key without one is a pure number.
  std::string case_unit = "1";
  dem::DemCase probe;
  dem::visit_fields(probe, [&](std::string_view name, auto&, const char* doc) {
    if (name == key && !unit_in_text(doc).empty()) case_unit = std::string(unit_in_text(doc));
  });
  std::vector<std::string> parts;
  std::size_t at = eq + 1;
  while (true) {
    const auto colon = text.find(':', at);
    parts.push_back(text.substr(at, colon == std::string::npos ? std::string::npos : colon - at));
    if (colon == std::string::npos) break;
    at = colon + 1;
  }
  for (std::size_t i = 0; i < parts.size() && i < 2; ++i) {
    std::string& v = parts[i];
    const Quantity q = parse_quantity(v, what + " " + key);
    if (q.unit.empty()) continue;  // a bare number is in the key's unit: kept as written
    v = format_double(convert_unit(q.value, q.unit, case_unit, what + " " + key));
  }
  std::string rebuilt = key + "=";
  for (std::size_t i = 0; i < parts.size(); ++i) rebuilt += (i ? ":" : "") + parts[i];
  return parse_param_range(rebuilt, what);
}

const std::vector<std::string>& validation_models() {
  static const std::vector<std::string> m{"com-map", "holmes", "tapped-ball", "tapped-ball-2e"};
  return m;
}

maps::AnyMap model_for_case(const std::string& model, const dem::DemCase& c, double landing_e) {
  const double e = c.restitution;
  if (model == "com-map")
    return maps::make_map("com-map", std::vector<Assignment>{{"e", e},
                                                             {"a", c.amplitude / 100.0},
                                                             {"omega", std::numbers::pi / c.tap_duration},
                                                             {"T", 1.0 / c.frequency},
                                                             {"N", static_cast<double>(c.n_spheres)},
                                                             {"g", c.gravity / 100.0}});
  if (model == "holmes") {
    const double w = 2 * std::numbers::pi * c.frequency;
    return maps::make_map("holmes", std::vector<Assignment>{{"alpha", e}, {"gamma", 2 * w * w * c.amplitude * (1 + e) / c.gravity}});
  }
  std::vector<Assignment> tap{{"a_cm", c.amplitude}, {"tau_s", c.tap_duration}, {"T_s", 1.0 / c.frequency}, {"g_cm_s2", c.gravity}};
  if (model == "tapped-ball") {
    tap.push_back({"e", e});
    return maps::make_map("tapped-ball", tap);
  }
  if (model == "tapped-ball-2e") {
    tap.push_back({"e", landing_e});
    tap.push_back({"e_launch", e});
    return maps::make_map("tapped-ball-2e", tap);
  }
  const std::string near = nearest_name(model, validation_models());
  std::string known;
  for (const auto& k : validation_models()) known += (known.empty() ? "" : ", ") + k;
  throw InvalidArgument("--model '" + model + "' is not a model family" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                        "; known: " + known);
}

double model_rise(const maps::AnyMap& model, const dem::DemCase& c, const Eigen::VectorXd& x) {
  const std::string name = maps::info(model).name;
  return std::visit(
      [&](const auto& m) -> double {
        using M = std::decay_t<decltype(m)>;
        if constexpr (is_model<M>) {
          return rise_of(m, name, c, state_t<M>(x));
        } else {
          throw InvalidArgument("model_rise: " + name + " is not a model family");
        }
      },
      model);
}

FlipBracket first_flip_bracket(const std::vector<double>& values, const std::vector<int>& periods) {
  TAPDYN_ASSERT(values.size() == periods.size());
  FlipBracket b;
  long long last1 = -1;
  for (std::size_t k = 0; k < periods.size(); ++k) {
    if (periods[k] == 1) last1 = static_cast<long long>(k);
    if (periods[k] == 2 && last1 >= 0) {
      std::size_t up = static_cast<std::size_t>(last1 + 1);
      while (periods[up] < 0) ++up;  // a failed run is no side of the bracket (k itself is a 2)
      b.found = true;
      b.lower = values[static_cast<std::size_t>(last1)];
      b.upper = values[up];
      return b;
    }
  }
  return b;
}

FlipRefinement refine_flip(const std::function<std::vector<int>(const std::vector<double>&)>& periods, double lower,
                           double upper, double rel_tol, int points, int max_rounds) {
  if (points < 1) throw InvalidArgument("refine_flip: points = " + std::to_string(points) + "; must be >= 1");
  FlipRefinement f{lower, upper, 0, 0};
  while (f.rounds < max_rounds && f.upper - f.lower > rel_tol * std::abs(f.upper)) {
    std::vector<double> xs;
    for (int i = 1; i <= points; ++i) xs.push_back(f.lower + (f.upper - f.lower) * i / (points + 1));
    const std::vector<int> ps = periods(xs);
    f.evaluations += points;
    ++f.rounds;
    // Every interior run failed: the same values would fail again (the DEM is deterministic).
    if (std::all_of(ps.begin(), ps.end(), [](int q) { return q < 0; })) break;
    // Keep [last period-1 value, next value]: the loss of period 1 lies there.
    double lo = f.lower, hi = f.upper;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (ps[i] < 0) continue;  // a failed run tells nothing about the period
      if (ps[i] == 1) {
        lo = xs[i];
      } else {
        hi = xs[i];
        break;
      }
    }
    f.lower = lo;
    f.upper = hi;
  }
  return f;
}

void validate(const ValidateConfig& c) {
  if (c.models.empty()) throw InvalidArgument("--model: give at least one model family");
  // Before the models and the DEM sweep are built from them (their messages name library fields).
  if (!(c.landing_e > 0 && c.landing_e < 1)) throw InvalidArgument("--landing-e = " + format_double(c.landing_e) + "; must be in (0, 1)");
  if (!(c.period.tolerance > 0 && std::isfinite(c.period.tolerance)))
    throw InvalidArgument("--period-tolerance = " + format_double(c.period.tolerance) + "; must be finite and > 0");
  for (const auto& m : c.models) (void)model_for_case(m, c.base, c.landing_e);
  if (c.param.count < 2) throw InvalidArgument("--param " + c.param.name + ": COUNT = " + std::to_string(c.param.count) + "; must be >= 2");
  DemSweepConfig dc;
  dc.base = run_case(c);
  dc.param = c.param;
  dc.taps = c.taps;
  dc.transient = c.transient;
  dc.period = c.period;
  dc.threads = c.threads;
  validate(dc);  // the key, the floor, taps, transient, the endpoints
  for (double v : {c.param.from, c.param.to})
    for (const auto& m : c.models) (void)model_for_case(m, at_value(c.base, c.param.name, v), c.landing_e);
  if (c.trial_taps < 0) throw InvalidArgument("--trial-taps = " + std::to_string(c.trial_taps) + "; must be >= 0 (0: the whole run)");
  if (c.model_transient < 0) throw InvalidArgument("--model-transient = " + std::to_string(c.model_transient) + "; must be >= 0");
  if (!(c.model_period_tolerance > 0)) throw InvalidArgument("--model-period-tolerance = " + format_double(c.model_period_tolerance) + "; must be > 0");
  if (!(c.flip_tolerance > 0 && c.flip_tolerance < 1)) throw InvalidArgument("--flip-tolerance = " + format_double(c.flip_tolerance) + "; must be in (0, 1)");
  if (c.flip_points < 1) throw InvalidArgument("--flip-points = " + std::to_string(c.flip_points) + "; must be >= 1");
  if (c.flip_rounds < 0) throw InvalidArgument("--flip-rounds = " + std::to_string(c.flip_rounds) + "; must be >= 0");
  if (!(c.holdout > 0 && c.holdout < 1)) throw InvalidArgument("--holdout = " + format_double(c.holdout) + "; must be in (0, 1)");
  if (c.divergence_values < 0 || c.divergence_values > c.param.count)
    throw InvalidArgument("--divergence-values = " + std::to_string(c.divergence_values) + "; must be in [0, COUNT = " +
                          std::to_string(c.param.count) + "]");
  if (!(c.divergence_shift != 0 && std::isfinite(c.divergence_shift)))
    throw InvalidArgument("--divergence-shift = " + format_double(c.divergence_shift) + " cm/s; must be finite and != 0");
  if (c.divergence_taps < 7) throw InvalidArgument("--divergence-taps = " + std::to_string(c.divergence_taps) + "; must be >= 7");
}

ValidationResult run_validation(const ValidateConfig& c) {
  validate(c);
  const auto t0 = std::chrono::steady_clock::now();
  ValidationResult res;
  DemValidation& d = res.dem;
  for (long long k = 0; k < c.param.count; ++k) d.values.push_back(c.param.value(k));
  d.runs = dem_batch(c, d.values, c.taps, 0.0);
  tally(d, d.runs);
  std::vector<int> periods;
  for (const auto& r : d.runs) periods.push_back(r.status == Status::ok ? r.period : -1);
  d.bracket = first_flip_bracket(d.values, periods);
  if (d.bracket.found) {
    const auto dem_periods = [&](const std::vector<double>& vs) {
      const auto rs = dem_batch(c, vs, c.taps, 0.0);
      tally(d, rs);
      std::vector<int> ps;
      for (const auto& r : rs) ps.push_back(r.status == Status::ok ? r.period : -1);
      return ps;
    };
    d.flip = refine_flip(dem_periods, d.bracket.lower, d.bracket.upper, c.flip_tolerance, c.flip_points, c.flip_rounds);
    d.flip_found = true;
  }
  // Twin runs for the divergence estimate, at evenly spread grid values.
  for (int j = 0; j < c.divergence_values; ++j) {
    const long long k = c.divergence_values == 1 ? c.param.count / 2
                                                 : (static_cast<long long>(j) * (c.param.count - 1)) / (c.divergence_values - 1);
    d.divergence_values.push_back(d.values[static_cast<std::size_t>(k)]);
  }
  if (!d.divergence_values.empty()) {
    const auto base = dem_batch(c, d.divergence_values, c.divergence_taps, 0.0);
    const auto twin = dem_batch(c, d.divergence_values, c.divergence_taps, c.divergence_shift);
    tally(d, base);
    tally(d, twin);
    for (std::size_t j = 0; j < base.size(); ++j) {
      std::string note;
      double rate = nan;
      if (base[j].status == Status::ok && twin[j].status == Status::ok) rate = divergence_rate(base[j].taps, twin[j].taps, c.divergence_taps,
                               at_value(c.base, c.param.name, d.divergence_values[j]), note);
      else note = "run failed: " + (base[j].status != Status::ok ? base[j].message : twin[j].message);
      d.divergence_rate.push_back(rate);
      d.divergence_note.push_back(note);
    }
  }
  for (const auto& name : c.models) {
    for (int fitted = 0; fitted <= (c.fit_values > 0 ? 1 : 0); ++fitted) {
      ModelValidation mv;
      std::function<maps::AnyMap(const dem::DemCase&)> make;
      if (fitted) {
        const FittedFamily fam = fit_family(name, c, d);
        mv.model = name + " (fitted)";
        if (fam.converged == 0) {
          mv.parameters = "no converged fit (" + std::to_string(fam.fits) + " tried" + (fam.note.empty() ? "" : "; " + fam.note) + ")";
          mv.failed = true;
          res.models.push_back(std::move(mv));
          continue;
        }
        std::string ps;
        for (std::size_t i = 0; i < fam.names.size(); ++i)
          ps += (i ? ", " : "") + fam.names[i] + (fam.scaled[i] ? " = " + format_double(fam.factor[i]) + " x conversion" : " = " + format_double(fam.factor[i]));
        mv.parameters = ps + " (median of " + std::to_string(fam.converged) + " converged fits of " + std::to_string(fam.fits) +
                        " on the taps before the held-back ones)";
        make = [fam, le = c.landing_e](const dem::DemCase& k) { return fam(k, le); };
      } else {
        mv.model = name;
        make = [name, le = c.landing_e](const dem::DemCase& k) { return model_for_case(name, k, le); };
        mv.parameters = describe_model(make(c.base)) +
                        (name == "tapped-ball-2e" ? " (e: --landing-e, no fit)" : " (from the case, no fit)");
      }
      std::visit(
          [&](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (is_model<M>) model_chain<M>(c, d, mv, make);
          },
          make(c.base));
      res.models.push_back(std::move(mv));
    }
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

namespace {

std::string fmt(double x) { return std::isnan(x) ? std::string("nan") : format_double(x); }
/// A value that may not exist (no flip in the range, too few taps for a rate): "none" then, a
/// documented word (summary.dat's header), never a NaN row (AtomicFile refuses those).
std::string fmt_optional(double x) { return std::isfinite(x) ? format_double(x) : std::string("none"); }
std::string fmt_short(double x, const char* f = "%.4g") {
  if (std::isnan(x)) return "–";
  if (std::isinf(x)) return x < 0 ? "−∞" : "+∞";  // λ1 of a superattracting orbit (the ball at rest at every tap)
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

double mean_finite(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  return n ? s / n : nan;
}

}  // namespace

std::vector<std::string> failed_run_lines(const ValidateConfig& c, const ValidationResult& r) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < r.dem.runs.size(); ++k)
    if (r.dem.runs[k].status != Status::ok)
      lines.push_back(c.param.name + " = " + format_double(r.dem.values[k]) + ": " + std::string(to_string(r.dem.runs[k].status)) +
                      (r.dem.runs[k].message.empty() ? "" : ": " + r.dem.runs[k].message) +
                      (r.dem.runs[k].status == Status::overlap_exceeded && c.trial_taps > 0
                           ? " (the time step was chosen on a trial of tap_start + " + std::to_string(c.trial_taps) +
                                 " taps; a later, harder impact overran it: --trial-taps 0 chooses it on the whole run)"
                           : ""));
  return lines;
}

std::string validation_table(const ValidateConfig& c, const ValidationResult& r) {
  const auto& d = r.dem;
  const std::string unit = c.param.name == "amplitude" ? " cm" : "";
  std::string s = "| model | first flip (" + c.param.name + unit + ") | DEM flip | relative error | method | one-step error of the apex (RMS cm, relative) | λ1 per tap (model) | DEM divergence per tap |\n";
  s += "|---|---|---|---|---|---|---|---|\n";
  const double dflip = d.flip_found ? d.flip.estimate() : nan;
  std::string dl;
  for (std::size_t j = 0; j < d.divergence_values.size(); ++j) dl += (j ? ", " : "") + fmt_short(d.divergence_rate[j], "%.3g");
  for (const auto& m : r.models) {
    if (m.failed) {
      s += "| " + m.model + " | – | – | – | – | – | – | – |\n";
      continue;
    }
    std::string lam;
    for (std::size_t j = 0; j < m.lambda1.size(); ++j) lam += (j ? ", " : "") + fmt_short(m.lambda1[j], "%.3g");
    const double rel = (m.flip_found && d.flip_found) ? (m.flip - dflip) / dflip : nan;
    s += "| " + m.model + " | " + (m.flip_found ? fmt_short(m.flip, "%.5g") + (m.outside ? " (outside the range)" : "") : "none (FROM/100 to 3 TO)") + " | " +
         (d.flip_found ? fmt_short(dflip, "%.5g") : "none in range") + " | " + (std::isnan(rel) ? "–" : fmt_short(100 * rel, "%+.1f") + " %") +
         " | " + (m.flip_found ? (m.flip_method.rfind("continuation", 0) == 0 ? "continuation" : "bisection") : "–") + " | " +
         fmt_short(m.prediction_rms) + ", " + fmt_short(m.prediction_relative, "%.3g") + " (" + std::to_string(m.predicted) + " taps) | " +
         lam + " | " + dl + " |\n";
  }
  return s;
}

std::vector<std::string> write_validation(const ValidateConfig& c, const ValidationResult& r, const Provenance& base,
                                          const std::string& dir, bool plot) {
  namespace fs = std::filesystem;
  const auto& d = r.dem;
  Provenance p = base;
  visit_fields(const_cast<dem::DemCase&>(c.base), [&](std::string_view name, auto& ref, const char*) {
    using T = std::remove_reference_t<decltype(ref)>;
    if (name == c.param.name) return;
    if constexpr (std::is_same_v<T, std::string>) p.add("case " + std::string(name), ref);
    else if constexpr (std::is_same_v<T, bool>) p.add("case " + std::string(name), std::string(ref ? "true" : "false"));
    else p.add("case " + std::string(name), ref);
  });
  p.add("param " + c.param.name, c.param.to_string() + (c.param.name == "amplitude" ? " (cm)" : ""));
  p.add("taps", c.taps);
  p.add("transient", c.transient);
  p.add("trial_taps", c.trial_taps);
  p.add("model_transient", c.model_transient);
  p.add("period_tolerance (DEM, on physical scales d, a pi/tau, 1)", c.period.tolerance);
  p.add("period_tolerance (models)", c.model_period_tolerance);
  p.add("max_period", static_cast<long long>(c.period.max_period));
  p.add("flip_tolerance", c.flip_tolerance);
  p.add("holdout", c.holdout);
  p.add("divergence_shift (cm/s)", c.divergence_shift);
  p.add("divergence_taps", c.divergence_taps);
  for (const auto& m : r.models) p.add("model " + m.model, m.parameters);
  p.note("com-map: published conversion gamma = 2 omega^2 a (1 + e) N / g, omega = pi/tap_duration (Blackmore, Rosato, Tricoche, "
         "Urban & Zou, Physica D 273-274, 14 (2014)); holmes: gamma = 2 omega^2 a (1 + e)/g, omega = 2 pi f (Holmes, J. Sound Vib. 84, 173 (1982))");
  p.note("observable: rise of the centre of mass per tap (cm); methods: docs/validation.md, 'tapdyn validate'");

  const std::string stage = dir + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(stage, ec);
  fs::create_directories(stage, ec);
  if (ec) throw IoError("cannot create '" + stage + "': " + ec.message());
  std::vector<std::string> names;
  try {
    {
      Provenance q = p;
      q.note("one row per DEM tap: PARAM, status (0 ok), period (0: none up to max_period), then taps.dat's columns, then");
      q.note("apex_above_rest = com_y_apex - com_y_start of tap 0 (cm; 0 without a take-off): the observable compared with the models");
      dem_section_notes(q);
      std::vector<std::string> cols{c.param.name, "status", "period"};
      for (const auto& s : dem_section_columns()) cols.push_back(s);
      cols.push_back("apex_above_rest");
      std::string body;
      for (std::size_t k = 0; k < d.values.size(); ++k) {
        std::string prefix = fmt(d.values[k]) + " " + std::to_string(code(d.runs[k].status)) + " " + std::to_string(d.runs[k].period) + " ";
        if (d.runs[k].status != Status::ok) {
          body += prefix;
          for (std::size_t i = 0; i <= dem_section_columns().size(); ++i) body += i ? " 0" : "0";
          body += '\n';
          continue;
        }
        const std::string rows = dem_section_rows(d.runs[k].taps);
        const double rest = d.runs[k].taps.front().com_y_start;
        std::size_t at = 0, j = 0;
        while (at < rows.size()) {
          const std::size_t nl = rows.find('\n', at);
          body += prefix;
          body.append(rows, at, nl - at);
          body += " " + fmt(dem_rise(d.runs[k].taps[j++], rest)) + "\n";
          at = nl + 1;
        }
      }
      write_table(stage + "/dem_orbits.dat", q, cols, body);
      names.push_back("dem_orbits.dat");
    }
    {
      Provenance q = p;
      q.note("one row per recorded model iterate after model_transient: model index (order of --model), PARAM, period, k, rise (cm)");
      for (std::size_t i = 0; i < r.models.size(); ++i) q.note("model " + std::to_string(i) + " = " + r.models[i].model);
      std::string body;
      for (std::size_t i = 0; i < r.models.size(); ++i)
        for (std::size_t k = 0; k < r.models[i].rises.size(); ++k)
          for (std::size_t j = 0; j < r.models[i].rises[k].size(); ++j)
            body += std::to_string(i) + " " + fmt(d.values[k]) + " " + std::to_string(r.models[i].periods[k]) + " " + std::to_string(j) + " " +
                    fmt(r.models[i].rises[k][j]) + "\n";
      write_table(stage + "/models_orbits.dat", q, {"model", c.param.name, "period", "k", "rise"}, body);
      names.push_back("models_orbits.dat");
    }
    {
      Provenance q = p;
      q.note("one row per model: flips in the swept key's units; rel_error = (model - DEM)/DEM; 'none': not available (no flip in");
      q.note("the range, no held-back taps, no finite exponent), in any column but model and predicted_taps;");
      q.note("prediction: RMS one-step error of the rise on held-back taps (cm) and relative to the RMS rise there;");
      q.note("lambda1_mean: mean over the divergence values of the model's lambda1 per tap; dem_divergence_mean: mean DEM twin-run rate");
      q.note("dem flip bracket: [" + fmt(d.flip.lower) + ", " + fmt(d.flip.upper) + "] after " + std::to_string(d.flip.rounds) + " rounds (" +
             std::to_string(d.flip.evaluations) + " extra DEM runs)");
      for (std::size_t i = 0; i < r.models.size(); ++i) q.note("model " + std::to_string(i) + " " + r.models[i].model + ": flip by " + r.models[i].flip_method);
      std::string body;
      const double dflip = d.flip_found ? d.flip.estimate() : nan;
      for (std::size_t i = 0; i < r.models.size(); ++i) {
        const auto& m = r.models[i];
        const double mf = m.flip_found ? m.flip : nan;
        body += std::to_string(i) + " " + fmt_optional(dflip) + " " + fmt_optional(mf) + " " + fmt_optional((mf - dflip) / dflip) + " " +
                fmt_optional(m.prediction_rms) + " " + fmt_optional(m.prediction_relative) + " " + std::to_string(m.predicted) + " " +
                fmt_optional(mean_finite(m.lambda1)) + " " + fmt_optional(mean_finite(d.divergence_rate)) + "\n";
      }
      write_table(stage + "/summary.dat", q,
                  {"model", "dem_flip", "model_flip", "rel_error", "prediction_rms_cm", "prediction_rel", "predicted_taps", "lambda1_mean",
                   "dem_divergence_mean"},
                  body);
      names.push_back("summary.dat");
    }
    {
      std::string s = "# Validation: " + c.base.title + "\n\n";
      s += "```\n" + p.render() + "```\n\n";
      s += "DEM: " + std::to_string(d.dem_runs) + " runs, " + format_double(static_cast<double>(d.particle_steps)) + " particle-steps, " +
           fmt_short(d.compute_seconds, "%.1f") + " s of run time (sum over runs), wall " + fmt_short(r.wall_seconds, "%.1f") + " s.\n\n";
      if (const auto failed = failed_run_lines(c, r); !failed.empty()) {
        s += "**DEM runs that failed** (their rows carry the status; left out of periods, flips, errors and fits):\n\n";
        for (const auto& line : failed) s += "- " + line + "\n";
        s += "\n";
      }
      if (d.flip_found)
        s += "DEM first flip (loss of period 1 before period 2): " + c.param.name + " = " + fmt_short(d.flip.estimate(), "%.5g") + " (bracket [" +
             fmt_short(d.flip.lower, "%.6g") + ", " + fmt_short(d.flip.upper, "%.6g") + "] after " + std::to_string(d.flip.evaluations) + " extra runs).\n\n";
      else
        s += "DEM: no period-1 value followed by a period-2 value in the range (periods:";
      if (!d.flip_found) {
        for (const auto& rr : d.runs) s += " " + std::to_string(rr.period);
        s += ").\n\n";
      }
      s += validation_table(c, r) + "\n";
      s += "λ1 and the DEM divergence at " + c.param.name + " =";
      for (double v : d.divergence_values) s += " " + fmt_short(v, "%.4g");
      s += " (DEM twin runs: ";
      for (std::size_t j = 0; j < d.divergence_note.size(); ++j) s += (j ? "; " : "") + d.divergence_note[j];
      s += ").\n\n";
      for (const auto& m : r.models) {
        s += "* **" + m.model + "** (" + m.parameters + "): flip by " + (m.flip_found ? m.flip_method : "none in range") + ".";
        if (!m.lambda_note.empty()) s += " λ1: " + m.lambda_note + ".";
        s += "\n";
      }
      for (const auto& m : r.models)
        if (m.model == "com-map") {
          s += "\n**The published conversion (com-map)** ";
          if (m.flip_found && d.flip_found)
            s += "puts the first flip at " + fmt_short(m.flip, "%.4g") + " against the DEM's " + fmt_short(d.flip.estimate(), "%.4g") +
                 ": a factor " + fmt_short(d.flip.estimate() / m.flip, "%.3g") + " (" + fmt_short(100 * (m.flip - d.flip.estimate()) / d.flip.estimate(), "%+.0f") +
                 " %); its one-step prediction of the rise is off by " + fmt_short(m.prediction_relative, "%.3g") + " of the DEM's RMS rise.\n";
          else
            s += "has " + std::string(m.flip_found ? "a flip but the DEM has none in the range" : "no flip in the range") + ".\n";
        }
      AtomicFile f(stage + "/report.md");
      f.write(s);
      f.commit();
      names.push_back("report.md");
    }
    if (plot) {
      // Orbit diagrams side by side: the DEM, then each model, with the located flips as vertical lines.
      std::size_t panels = 1;
      for (const auto& m : r.models) panels += m.failed ? 0 : 1;
      const std::size_t cols = panels <= 3 ? panels : 3, rows = (panels + cols - 1) / cols;
      const std::string dem_file = stage + "/dem_orbits.dat", mod_file = stage + "/models_orbits.dat";
      std::string s = "set datafile commentschars '#'\nset multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) +
                      " title " + gnuplot_quote(c.base.title + ": orbit diagrams over " + c.param.name) + "\n";
      s += "set key off\nset xlabel " + gnuplot_quote(c.param.name + (c.param.name == "amplitude" ? " (cm)" : "")) +
           "\nset ylabel 'apex of the centre of mass above rest (cm)'\nset xrange [" + fmt(c.param.from) + ":" + fmt(c.param.to) + "]\n";
      auto arrow = [&](double x) {
        return "set arrow 1 from " + fmt(x) + ", graph 0 to " + fmt(x) + ", graph 1 nohead dt 2 lc rgb '#c02020'\n";
      };
      s += d.flip_found ? arrow(d.flip.estimate()) : "unset arrow 1\n";
      s += "set title 'DEM" + (d.flip_found ? std::string(": first flip ") + fmt_short(d.flip.estimate(), "%.4g") : std::string()) + "'\n";
      const std::string apex_col = std::to_string(4 + dem_section_columns().size());
      s += "plot " + gnuplot_quote(dem_file) + " using 1:(($2 == 0 && $4 >= " + std::to_string(c.transient) + ") ? $" + apex_col +
           " : 1/0) with points pt 7 ps 0.3 lc rgb '#102040'\n";
      for (std::size_t i = 0; i < r.models.size(); ++i) {
        const auto& m = r.models[i];
        if (m.failed) continue;
        s += m.flip_found && !m.outside ? arrow(m.flip) : "unset arrow 1\n";
        s += "set title " + gnuplot_quote(m.model + (m.flip_found ? ": first flip " + fmt_short(m.flip, "%.4g") + (m.outside ? " (outside)" : "") : std::string(": no flip"))) + "\n";
        s += "plot " + gnuplot_quote(mod_file) + " using 2:($1 == " + std::to_string(i) + " ? $5 : 1/0) with points pt 7 ps 0.3 lc rgb '#205020'\n";
      }
      s += "unset multiplot\n";
      render_png(stage + "/validation.png", s, static_cast<int>(500 * cols), static_cast<int>(420 * rows) + 40);
      names.push_back("validation.png");
    }
    // All files exist: publish them together (one rename of the directory when it is new).
    if (!fs::exists(dir)) {
      fs::rename(stage, dir, ec);
      if (ec) throw IoError("cannot rename '" + stage + "' to '" + dir + "': " + ec.message());
    } else {
      for (const auto& n : names) {
        fs::rename(stage + "/" + n, dir + "/" + n, ec);
        if (ec) throw IoError("cannot move '" + n + "' into '" + dir + "': " + ec.message());
      }
      fs::remove_all(stage, ec);
    }
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(dir + "/" + n);
  return out;
}

}  // namespace tapdyn::app
