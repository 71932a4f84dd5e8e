// SPDX-License-Identifier: MIT
// Fits of reduced models to the DEM column's section data (docs/methods/fit.md).
#include "tapdyn/app/fit.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/wrap.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/dem/output.hpp"
#include "tapdyn/maps/com_map.hpp"
#include "tapdyn/maps/holmes.hpp"
#include "tapdyn/maps/tapped_ball.hpp"

namespace tapdyn::app {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

enum class Kind { com_map, holmes, tapped_ball, tapped_ball_2e };

/// One parameter of a model: its name, unit, evaluation domain and whether it is fitted by default.
struct ParamDef {
  std::string name, unit;
  double lo, hi;  ///< the model is evaluated at the value clamped into [lo, hi]
  bool fitted;    ///< fitted by default (else fixed from the case unless --free)
};

/// Observable of a step: name and unit.
struct ObsDef {
  std::string name, unit;
};

struct ModelDef {
  Kind kind;
  std::vector<ParamDef> params;
  std::vector<ObsDef> observables;
  int taps_per_step;  ///< taps a step reads (the step n → n+1 of the tapped ball reads n and n+1)
};

// Evaluation domains. e < 1 strictly: the bounces on the resting floor are summed as a geometric
// series (tapped_ball.cpp), which needs e < 1; 1e-9 keeps the closed form finite.
constexpr double e_lo = 1e-9, e_hi = 1.0 - 1e-9;
constexpr double inf = std::numeric_limits<double>::infinity();

const ModelDef& model_def(const std::string& name) {
  static const ModelDef com{Kind::com_map,
                            {{"rho", "1", -inf, inf, true}, {"gamma", "1", -inf, inf, true}, {"P", "rad", 1e-12, inf, false}},
                            {{"theta_next", "rad"}, {"v_next", "1"}},
                            3};
  static const ModelDef holmes{Kind::holmes,
                               {{"alpha", "1", -inf, inf, true}, {"gamma", "1", -inf, inf, true}},
                               {{"phi_next", "rad"}, {"v_next", "1"}},
                               3};
  static const std::vector<ObsDef> ball_obs{{"rise", "cm"},     {"v_takeoff", "cm/s"}, {"phase_impact", "1"},
                                            {"v_impact", "cm/s"}, {"h_next", "cm"},      {"v_next", "cm/s"}};
  static const ModelDef ball{Kind::tapped_ball,
                             {{"e", "1", e_lo, e_hi, true},
                              {"a_cm", "cm", 1e-9, inf, false},
                              {"tau_s", "s", 1e-9, inf, false},
                              {"T_s", "s", 1e-9, inf, false},
                              {"g_cm_s2", "cm/s^2", 1e-9, inf, false}},
                             ball_obs,
                             2};
  static const ModelDef ball2{Kind::tapped_ball_2e,
                              {{"e", "1", e_lo, e_hi, true},
                               {"e_launch", "1", 0.0, 1.0, true},
                               {"a_cm", "cm", 1e-9, inf, false},
                               {"tau_s", "s", 1e-9, inf, false},
                               {"T_s", "s", 1e-9, inf, false},
                               {"g_cm_s2", "cm/s^2", 1e-9, inf, false}},
                              ball_obs,
                              2};
  check_fit_model(name);
  if (name == "com-map") return com;
  if (name == "holmes") return holmes;
  if (name == "tapped-ball") return ball;
  return ball2;
}

/// ω = π/τ, the half sine's angular frequency (rad/s).
double omega(const FitPhysical& p) { return pi / p.tau_s; }
/// Ω = 2π/T, the tap frequency as a phase rate (Holmes' table period is the tap period).
double omega_tap(const FitPhysical& p) { return 2 * pi / p.T_s; }

/// The value of every parameter of the model implied by the physical case (the published conversion).
double physical_value(Kind k, const std::string& name, const FitPhysical& p) {
  const double w = omega(p), W = omega_tap(p);
  if (name == "rho" || name == "alpha" || name == "e" || name == "e_launch") return p.e;
  if (name == "gamma" && k == Kind::com_map) return 2 * w * w * p.a_cm * (1 + p.e) * p.N / p.g_cm_s2;
  if (name == "gamma" && k == Kind::holmes) return 2 * W * W * p.a_cm * (1 + p.e) / p.g_cm_s2;
  if (name == "P") return w * p.T_s;
  if (name == "a_cm") return p.a_cm;
  if (name == "tau_s") return p.tau_s;
  if (name == "T_s") return p.T_s;
  if (name == "g_cm_s2") return p.g_cm_s2;
  return nan;
}

/// Everything a step evaluation needs: the model, all its parameter values, and the data mapping.
struct Evaluator {
  const ModelDef* def = nullptr;
  std::vector<double> values;          ///< every parameter of def, in def order
  std::vector<int> obs;                ///< indices into def->observables that are compared
  FitPhysical phys;
  double rest_height = 0.0, rest_tol = 1e-3;

  double value(const std::string& name) const {
    for (std::size_t i = 0; i < def->params.size(); ++i)
      if (def->params[i].name == name)
        return std::clamp(values[i], def->params[i].lo, def->params[i].hi);
    TAPDYN_ASSERT(false);
    return nan;
  }
  bool needs_next() const {
    if (def->kind == Kind::com_map || def->kind == Kind::holmes) return true;
    for (int k : obs)
      if (k >= 4) return true;  // h_next, v_next
    return false;
  }
  int span() const { return def->kind == Kind::com_map || def->kind == Kind::holmes ? 3 : (needs_next() ? 2 : 1); }

  /// The state of the tapped ball at tap s's start: (h, v), snapped to rest within rest_tol.
  Eigen::Vector2d ball_state(const dem::TapSection& s) const {
    const double h = s.com_y_start - rest_height, v = s.com_v_start;
    const double reach = std::max(h, 0.0) + v * v / (2 * phys.g_cm_s2);
    if (reach < rest_tol) return {0.0, 0.0};
    return {std::max(h, 0.0), v};
  }

  /// (phase, velocity in phase units) of the com-map / holmes state built from taps a (impact) and b
  /// (the next impact's speed = the speed after a's, the high-bounce identity).
  Eigen::Vector2d impact_state(const dem::TapSection& a, const dem::TapSection& b) const {
    if (def->kind == Kind::com_map) {
      const double P = value("P"), w = omega(phys);
      const double gstar = phys.g_cm_s2 / phys.N;  // g* = g/N (Blackmore et al.)
      return {wrap(P * a.phase_impact, P), 2 * w * (-b.v_impact) / gstar};
    }
    const double W = omega_tap(phys);
    return {wrap(2 * pi * a.phase_impact, 2 * pi), 2 * W * (-b.v_impact) / phys.g_cm_s2};
  }

  /// Whether step i is defined (enough consecutive taps with the events the mapping reads).
  bool defined(const std::vector<dem::TapSection>& taps, std::size_t i) const {
    const auto n = static_cast<std::size_t>(span());
    if (i + n > taps.size()) return false;
    for (std::size_t j = 1; j < n; ++j)
      if (taps[i + j].tap != taps[i].tap + static_cast<long long>(j)) return false;
    if (def->kind == Kind::com_map || def->kind == Kind::holmes)
      for (std::size_t j = 0; j < n; ++j)
        if (!taps[i + j].impacted) return false;
    return true;
  }

  /// All observables of def (every one, in def order) predicted and observed for step i.
  void step(const std::vector<dem::TapSection>& taps, std::size_t i, Eigen::VectorXd& pred,
            Eigen::VectorXd& seen) const {
    const auto& o = def->observables;
    pred.resize(static_cast<Eigen::Index>(o.size()));
    seen.resize(pred.size());
    if (def->kind == Kind::com_map || def->kind == Kind::holmes) {
      const Eigen::Vector2d x = impact_state(taps[i], taps[i + 1]);
      const Eigen::Vector2d y = impact_state(taps[i + 1], taps[i + 2]);
      Eigen::Vector2d fx;
      double period = 2 * pi;
      if (def->kind == Kind::com_map) {
        maps::ComMap m;
        m.rho = value("rho");
        m.gamma = value("gamma");
        m.period = period = value("P");
        fx = m(x);
      } else {
        maps::HolmesMap m;
        m.alpha = value("alpha");
        m.gamma = value("gamma");
        fx = m(x);
      }
      // The phase residual is compared on the circle: the predicted phase minus the observed one in
      // (−P/2, P/2], so that the observed y(0) near P and a prediction near 0 are close.
      pred << y(0) + (wrap(fx(0) - y(0) + period / 2, period) - period / 2), fx(1);
      seen << y(0), y(1);
      return;
    }
    const dem::TapSection& s = taps[i];
    const Eigen::Vector2d x = ball_state(s);
    const double a = value("a_cm"), tau = value("tau_s"), T = value("T_s"), g = value("g_cm_s2");
    maps::TapBallEvents ev;
    Eigen::Vector2d img(nan, nan);
    if (def->kind == Kind::tapped_ball) {
      maps::TappedBallMap m;
      m.a = a, m.tau = tau, m.period = std::max(T, tau), m.e = value("e"), m.g = g, m.min_flight = phys.min_flight_s;
      ev = m.events(x);
      if (needs_next()) img = m(x);
    } else {
      maps::TappedBallTwoRestitutionMap m;
      m.a = a, m.tau = tau, m.period = std::max(T, tau), m.e = value("e"), m.e_launch = value("e_launch"), m.g = g;
      m.min_flight = phys.min_flight_s;
      ev = m.events(x);
      if (needs_next()) img = m(x);
    }
    // taps.dat's convention: event columns are 0 when the event did not happen (both sides).
    pred << (ev.took_off ? ev.y_apex - x(0) : 0.0), (ev.took_off ? ev.v_takeoff : 0.0),
        (ev.impacted ? ev.t_impact / T : 0.0), (ev.impacted ? ev.v_impact : 0.0), img(0), img(1);
    double h_next = nan, v_next = nan;
    if (i + 1 < taps.size() && taps[i + 1].tap == s.tap + 1) {
      h_next = taps[i + 1].com_y_start - rest_height;
      v_next = taps[i + 1].com_v_start;
    }
    seen << (s.took_off ? s.com_y_apex - s.com_y_start : 0.0), (s.took_off ? s.v_takeoff : 0.0),
        (s.impacted ? s.phase_impact : 0.0), (s.impacted ? s.v_impact : 0.0), h_next, v_next;
  }
};

int find_index(const std::vector<std::string>& names, const std::string& n) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  return -1;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<std::string> param_names(const ModelDef& d) {
  std::vector<std::string> n;
  for (const auto& p : d.params) n.push_back(p.name);
  return n;
}
std::vector<std::string> obs_names(const ModelDef& d) {
  std::vector<std::string> n;
  for (const auto& o : d.observables) n.push_back(o.name);
  return n;
}

/// The evaluator and the fitted indices for a model and options (validated).
struct Setup {
  Evaluator ev;
  std::vector<int> fitted;  ///< indices into def.params
};

Setup make_setup(const std::string& model, const FitOptions& o) {
  validate(model, o);
  const ModelDef& d = model_def(model);
  Setup s;
  s.ev.def = &d;
  s.ev.phys = o.physical;
  s.ev.rest_tol = o.rest_tolerance_cm;
  for (const auto& p : d.params) s.ev.values.push_back(physical_value(d.kind, p.name, o.physical));
  const auto pn = param_names(d), on = obs_names(d);
  for (std::size_t i = 0; i < d.params.size(); ++i) {
    bool fit = d.params[i].fitted;
    for (const auto& f : o.free)
      if (f == d.params[i].name) fit = true;
    for (const auto& [n, v] : o.fixed)
      if (n == d.params[i].name) {
        fit = false;
        s.ev.values[i] = v;
      }
    for (const auto& [n, v] : o.initial)
      if (n == d.params[i].name) s.ev.values[i] = v;
    if (fit) s.fitted.push_back(static_cast<int>(i));
  }
  if (o.observables.empty())
    for (std::size_t k = 0; k < d.observables.size(); ++k) s.ev.obs.push_back(static_cast<int>(k));
  else
    for (const auto& n : o.observables) s.ev.obs.push_back(find_index(on, n));
  return s;
}

/// GSL callback state.
struct Problem {
  Evaluator ev;
  const std::vector<int>* fitted;
  const std::vector<dem::TapSection>* taps;
  std::vector<std::size_t> steps;
  std::vector<double> sigma;  ///< per compared observable
};

int residual_f(const gsl_vector* x, void* params, gsl_vector* f) {
  auto* pr = static_cast<Problem*>(params);
  Evaluator ev = pr->ev;
  for (std::size_t j = 0; j < pr->fitted->size(); ++j)
    ev.values[static_cast<std::size_t>((*pr->fitted)[j])] = gsl_vector_get(x, j);
  Eigen::VectorXd p, s;
  std::size_t r = 0;
  const std::size_t m = ev.obs.size();
  for (std::size_t i : pr->steps) {
    ev.step(*pr->taps, i, p, s);
    for (std::size_t k = 0; k < m; ++k) {
      const double d = (p(ev.obs[k]) - s(ev.obs[k])) / pr->sigma[k];
      // A model evaluation that failed (the event search) gives a non-finite value: GSL's trust
      // region then rejects the step, so the fit moves elsewhere or reports no progress.
      gsl_vector_set(f, r++, d);
    }
  }
  (void)m;
  return GSL_SUCCESS;
}

struct GslFit {
  int gsl_status = 0, info = 0, iterations = 0;
  std::vector<double> x;
  Eigen::MatrixXd jac;   ///< weighted Jacobian at the optimum
  Eigen::MatrixXd jtj_inv;
  Eigen::VectorXd f;     ///< weighted residuals
  bool finite = true;
};

GslFit run_gsl(Problem& pr, const std::vector<double>& x0, const FitOptions& o) {
  const std::size_t n = pr.steps.size() * pr.ev.obs.size(), p = x0.size();
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.trs = gsl_multifit_nlinear_trs_lm;
  // Central differences: the Jacobian's error O(h²) ~ ε^(2/3) rather than O(√ε), which the
  // standard errors and the singularity test read.
  fp.fdtype = GSL_MULTIFIT_NLINEAR_CTRDIFF;
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, p);
  if (!w) throw Error("gsl_multifit_nlinear_alloc failed (n = " + std::to_string(n) + ", p = " + std::to_string(p) + ")");
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual_f;
  fdf.df = nullptr;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &pr;
  gsl_vector* xv = gsl_vector_alloc(p);
  for (std::size_t j = 0; j < p; ++j) gsl_vector_set(xv, j, x0[j]);
  GslFit out;
  int st = gsl_multifit_nlinear_init(xv, &fdf, w);
  if (st == GSL_SUCCESS)
    st = gsl_multifit_nlinear_driver(static_cast<std::size_t>(o.max_iterations), o.xtol, o.gtol, o.ftol, nullptr,
                                     nullptr, &out.info, w);
  out.gsl_status = st;
  out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  const gsl_vector* xs = gsl_multifit_nlinear_position(w);
  const gsl_vector* fs = gsl_multifit_nlinear_residual(w);
  const gsl_matrix* J = gsl_multifit_nlinear_jac(w);
  out.x.resize(p);
  for (std::size_t j = 0; j < p; ++j) out.x[j] = gsl_vector_get(xs, j);
  out.f.resize(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) out.f(static_cast<Eigen::Index>(i)) = gsl_vector_get(fs, i);
  out.jac.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < p; ++j)
      out.jac(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = gsl_matrix_get(J, i, j);
  out.finite = out.f.allFinite() && out.jac.allFinite();
  if (out.finite) {
    gsl_matrix* cov = gsl_matrix_alloc(p, p);
    // epsrel = 0: no column is dropped, so a singular JᵀJ shows as such (tested separately below).
    const int cs = gsl_multifit_nlinear_covar(J, 0.0, cov);
    out.jtj_inv.resize(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
    for (std::size_t i = 0; i < p; ++i)
      for (std::size_t j = 0; j < p; ++j)
        out.jtj_inv(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = gsl_matrix_get(cov, i, j);
    if (cs != GSL_SUCCESS) out.jtj_inv.setConstant(nan);
    gsl_matrix_free(cov);
  }
  gsl_vector_free(xv);
  gsl_multifit_nlinear_free(w);
  return out;
}

/// Reciprocal condition number of JᵀJ in correlation form (scale-free: parameters of different
/// magnitude do not make it small); 0 if a column of J vanishes (a parameter without effect).
double correlation_rcond(const Eigen::MatrixXd& J) {
  const Eigen::MatrixXd M = J.transpose() * J;
  const Eigen::VectorXd d = M.diagonal();
  if ((d.array() <= 0.0).any()) return 0.0;
  const Eigen::VectorXd s = d.array().rsqrt();
  const Eigen::MatrixXd C = s.asDiagonal() * M * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd ev = es.eigenvalues();
  return ev.maxCoeff() > 0.0 ? std::max(0.0, ev.minCoeff()) / ev.maxCoeff() : 0.0;
}

}  // namespace

std::string_view to_string(FitStatus s) {
  switch (s) {
    case FitStatus::converged: return "converged";
    case FitStatus::not_converged: return "not_converged";
    case FitStatus::singular: return "singular";
    case FitStatus::too_few: return "too_few";
  }
  return "?";
}

const std::vector<std::string>& fit_model_names() {
  static const std::vector<std::string> n{"com-map", "holmes", "tapped-ball", "tapped-ball-2e"};
  return n;
}

void check_fit_model(const std::string& model) {
  const auto& n = fit_model_names();
  if (std::find(n.begin(), n.end(), model) != n.end()) return;
  const std::string near = nearest_name(model, n);
  throw InvalidArgument("--model: unknown model '" + model + "'; known: " + join(n) +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

const std::vector<std::pair<std::string, std::string>>& fit_physical_keys() {
  static const std::vector<std::pair<std::string, std::string>> k{
      {"a_cm", "cm"}, {"tau_s", "s"}, {"T_s", "s"}, {"g_cm_s2", "cm/s^2"}, {"e", "1"}, {"N", "1"}, {"min_flight_s", "s"}};
  return k;
}

void set_physical(FitPhysical& p, const std::string& key, double value) {
  // Unit-less spellings of keys that have a unit: refuse rather than guess the unit (the com-map
  // takes a in m, the DEM a in cm; a value meant in one must not pass for the other).
  static const std::vector<std::pair<std::string, std::string>> bare{
      {"a", "a_cm (cm; the com-map's a in m is a_cm/100)"}, {"amplitude", "a_cm (cm)"},
      {"tau", "tau_s (s)"}, {"tap_duration", "tau_s (s)"}, {"T", "T_s (s)"}, {"g", "g_cm_s2 (cm/s^2)"},
      {"gravity", "g_cm_s2 (cm/s^2)"}, {"omega", "tau_s (s; omega = pi/tau_s)"}, {"frequency", "T_s (s; T = 1/f)"},
      {"restitution", "e"}, {"n_spheres", "N"}, {"min_flight", "min_flight_s (s)"}};
  for (const auto& [b, use] : bare)
    if (key == b)
      throw InvalidArgument("--set " + key + "=" + format_double(value) + ": '" + key +
                            "' has no unit; use " + use + " (the section data are in cm, s)");
  auto positive = [&](double& f) {
    if (!(value > 0.0 && std::isfinite(value)))
      throw InvalidArgument("--set " + key + " = " + format_double(value) + "; must be > 0 and finite");
    f = value;
  };
  if (key == "a_cm") return positive(p.a_cm);
  if (key == "tau_s") return positive(p.tau_s);
  if (key == "T_s") return positive(p.T_s);
  if (key == "g_cm_s2") return positive(p.g_cm_s2);
  if (key == "e") {
    if (!(value > 0.0 && value < 1.0)) throw InvalidArgument("--set e = " + format_double(value) + "; must be in (0, 1)");
    p.e = value;
    return;
  }
  if (key == "N") {
    if (!(value >= 1.0 && std::isfinite(value))) throw InvalidArgument("--set N = " + format_double(value) + "; must be >= 1");
    p.N = value;
    return;
  }
  if (key == "min_flight_s") {
    if (!(value >= 0.0 && std::isfinite(value)))
      throw InvalidArgument("--set min_flight_s = " + format_double(value) + "; must be >= 0");
    p.min_flight_s = value;
    return;
  }
  std::vector<std::string> keys;
  for (const auto& [k, u] : fit_physical_keys()) keys.push_back(k);
  const std::string near = nearest_name(key, keys);
  throw InvalidArgument("--set: unknown key '" + key + "'; known: " + join(keys) +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

void validate(const std::string& model, const FitOptions& o) {
  check_fit_model(model);
  const ModelDef& d = model_def(model);
  const auto pn = param_names(d), on = obs_names(d);
  for (const auto& n : o.observables)
    if (find_index(on, n) < 0)
      throw InvalidArgument("--observables: '" + n + "' is not an observable of " + model + "; known: " + join(on));
  for (const auto& [n, s] : o.sigma) {
    if (find_index(on, n) < 0)
      throw InvalidArgument("--sigma: '" + n + "' is not an observable of " + model + "; known: " + join(on));
    if (!(s > 0.0 && std::isfinite(s))) throw InvalidArgument("--sigma " + n + " = " + format_double(s) + "; must be > 0");
  }
  auto check_param = [&](const std::string& flag, const std::string& n) {
    if (find_index(pn, n) < 0)
      throw InvalidArgument(flag + ": '" + n + "' is not a parameter of " + model + "; known: " + join(pn));
  };
  for (const auto& n : o.free) check_param("--free", n);
  for (const auto& [n, v] : o.fixed) {
    check_param("--fix", n);
    if (!std::isfinite(v)) throw InvalidArgument("--fix " + n + " = " + format_double(v) + "; must be finite");
  }
  for (const auto& [n, v] : o.initial) {
    check_param("--initial", n);
    if (!std::isfinite(v)) throw InvalidArgument("--initial " + n + " = " + format_double(v) + "; must be finite");
  }
  if (o.max_iterations < 1)
    throw InvalidArgument("FitOptions::max_iterations = " + std::to_string(o.max_iterations) + "; must be >= 1");
  for (auto [name, v] : {std::pair{"xtol", o.xtol}, {"gtol", o.gtol}, {"ftol", o.ftol}, {"rcond_min", o.rcond_min},
                         {"rest_tolerance_cm", o.rest_tolerance_cm}})
    if (!(v >= 0.0 && std::isfinite(v)))
      throw InvalidArgument(std::string("FitOptions::") + name + " = " + format_double(v) + "; must be >= 0");
  if (!std::isnan(o.rest_height_cm) && !std::isfinite(o.rest_height_cm))
    throw InvalidArgument("--rest-height = " + format_double(o.rest_height_cm) + "; must be finite");
  // At least one parameter fitted.
  std::size_t nfit = 0;
  for (const auto& p : d.params) {
    bool fit = p.fitted;
    for (const auto& f : o.free) fit = fit || f == p.name;
    for (const auto& [n, v] : o.fixed) fit = fit && n != p.name;
    nfit += fit ? 1 : 0;
  }
  if (nfit == 0) throw InvalidArgument("--fix: every parameter of " + model + " is fixed; nothing to fit");
}

FitResult fit_model(const std::string& model, const std::vector<dem::TapSection>& taps, const FitOptions& o) {
  Setup su = make_setup(model, o);
  const ModelDef& d = *su.ev.def;
  Problem pr;
  pr.fitted = &su.fitted;
  pr.taps = &taps;
  if (d.kind == Kind::tapped_ball || d.kind == Kind::tapped_ball_2e) {
    su.ev.rest_height = std::isnan(o.rest_height_cm) ? (taps.empty() ? 0.0 : taps.front().com_y_start) : o.rest_height_cm;
  }
  pr.ev = su.ev;
  for (std::size_t i = 0; i < taps.size(); ++i)
    if (pr.ev.defined(taps, i)) pr.steps.push_back(i);
  const std::size_t m = pr.ev.obs.size(), p = su.fitted.size();
  const std::size_t n = pr.steps.size() * m;
  if (n <= p) {
    // dof >= 1 is needed for s² = χ²/dof; each step gives m residuals and reads span() taps.
    const std::size_t steps_needed = (p + 1 + m - 1) / m;
    const std::size_t taps_needed = steps_needed + static_cast<std::size_t>(pr.ev.span()) - 1;
    throw InvalidArgument("fit: " + std::to_string(pr.steps.size()) + " usable steps (" + std::to_string(n) +
                          " residuals) for " + std::to_string(p) + " fitted parameters of " + model + "; needs at least " +
                          std::to_string(taps_needed) + " consecutive taps" +
                          (d.kind == Kind::com_map || d.kind == Kind::holmes ? " with an impact" : "") + " (" +
                          std::to_string(steps_needed) + " steps of " + std::to_string(pr.ev.span()) + " taps)");
  }
  FitResult r;
  r.model = model;
  r.options = o;
  r.rest_height_cm = su.ev.rest_height;
  for (int k : pr.ev.obs) {
    r.observables.push_back(d.observables[static_cast<std::size_t>(k)].name);
    r.observable_units.push_back(d.observables[static_cast<std::size_t>(k)].unit);
  }
  r.options.observables = r.observables;
  for (int j : su.fitted) {
    r.names.push_back(d.params[static_cast<std::size_t>(j)].name);
    r.units.push_back(d.params[static_cast<std::size_t>(j)].unit);
    r.initial.push_back(su.ev.values[static_cast<std::size_t>(j)]);
  }

  // Observed values per step (for the first-stage scales).
  Eigen::MatrixXd seen(static_cast<Eigen::Index>(pr.steps.size()), static_cast<Eigen::Index>(m));
  {
    Eigen::VectorXd pv, sv;
    for (std::size_t s = 0; s < pr.steps.size(); ++s) {
      pr.ev.step(taps, pr.steps[s], pv, sv);
      for (std::size_t k = 0; k < m; ++k)
        seen(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(k)) = sv(pr.ev.obs[k]);
    }
  }
  if (!seen.allFinite()) throw Error("fit: non-finite section data in the input");
  std::vector<bool> known(m, false);
  pr.sigma.assign(m, 1.0);
  for (std::size_t k = 0; k < m; ++k) {
    for (const auto& [nm, s] : o.sigma)
      if (nm == r.observables[k]) pr.sigma[k] = s, known[k] = true;
    if (!known[k]) {
      // First stage: the observable's spread across the steps (1 in its unit if it does not vary).
      const Eigen::VectorXd c = seen.col(static_cast<Eigen::Index>(k));
      const double sd = std::sqrt((c.array() - c.mean()).square().sum() / static_cast<double>(c.size()));
      pr.sigma[k] = sd > 0.0 ? sd : 1.0;
    }
  }
  GslFit g = run_gsl(pr, r.initial, o);
  const bool estimate = std::find(known.begin(), known.end(), false) != known.end();
  if (estimate && g.finite) {
    // Second stage (feasible weighted least squares): each estimated σ becomes the observable's
    // residual RMS at the first optimum, so every weighted residual has unit variance and
    // s² (JᵀJ)⁻¹ weighs the observables by their own scatter. Refit from the first optimum.
    for (std::size_t k = 0; k < m; ++k) {
      if (known[k]) continue;
      double ss = 0.0;
      for (std::size_t s = 0; s < pr.steps.size(); ++s) {
        const double d0 = g.f(static_cast<Eigen::Index>(s * m + k)) * pr.sigma[k];
        ss += d0 * d0;
      }
      const double rms = std::sqrt(ss / static_cast<double>(pr.steps.size()));
      if (rms > 0.0) pr.sigma[k] = rms;  // an exactly reproduced observable keeps its first-stage scale
    }
    g = run_gsl(pr, g.x, o);
  }
  r.sigma = pr.sigma;
  r.params = g.x;
  r.iterations = g.iterations;
  r.steps.clear();
  std::vector<bool> used(taps.size(), false);
  for (std::size_t i : pr.steps) {
    r.steps.push_back(taps[i].tap);
    for (std::size_t j = 0; j < static_cast<std::size_t>(pr.ev.span()); ++j) used[i + j] = true;
  }
  r.taps_used = std::count(used.begin(), used.end(), true);
  r.n_residuals = static_cast<long long>(n);
  r.dof = static_cast<long long>(n - p);
  r.residuals.resize(static_cast<Eigen::Index>(pr.steps.size()), static_cast<Eigen::Index>(m));
  r.rms.assign(m, 0.0);
  r.chi2 = g.f.squaredNorm();
  r.reduced_chi2 = r.chi2 / static_cast<double>(r.dof);
  for (std::size_t s = 0; s < pr.steps.size(); ++s)
    for (std::size_t k = 0; k < m; ++k) {
      const double v = g.f(static_cast<Eigen::Index>(s * m + k)) * pr.sigma[k];
      r.residuals(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(k)) = v;
      r.rms[k] += v * v;
    }
  for (auto& x : r.rms) x = std::sqrt(x / static_cast<double>(pr.steps.size()));
  r.std_errors.assign(p, 0.0);
  r.covariance = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));

  if (!g.finite) {
    r.status = FitStatus::not_converged;
    r.message = "the model could not be evaluated at the final parameters (non-finite residuals or Jacobian)";
    return r;
  }
  if (g.gsl_status == GSL_EMAXITER) {
    r.status = FitStatus::not_converged;
    r.message = "no convergence in " + std::to_string(o.max_iterations) + " iterations";
    return r;
  }
  const double rc = correlation_rcond(g.jac);
  const double gnorm = (g.jac.transpose() * g.f).lpNorm<Eigen::Infinity>();
  if (g.gsl_status != GSL_SUCCESS) {
    // GSL_ENOPROG: no step reduced the cost. At an exact optimum (noise-free data, residuals at
    // round-off) that is convergence; otherwise not. Accept when the gradient is at the level of
    // the residuals' own rounding (1e-6 relative to ‖J‖‖f‖, far above ε but far below a real slope).
    const double scale = g.jac.norm() * std::max(g.f.norm(), 1e-300);
    if (!(gnorm <= 1e-6 * scale)) {
      r.status = FitStatus::not_converged;
      r.message = std::string("GSL stopped: ") + gsl_strerror(g.gsl_status) + " (gradient " + format_double(gnorm) + ")";
      return r;
    }
  }
  if (!(rc >= o.rcond_min) || !g.jtj_inv.allFinite()) {
    r.status = FitStatus::singular;
    std::string which;
    const Eigen::VectorXd dg = (g.jac.transpose() * g.jac).diagonal();
    for (std::size_t j = 0; j < p; ++j)
      if (dg(static_cast<Eigen::Index>(j)) == 0.0) which += (which.empty() ? "" : ", ") + r.names[j];
    r.message = "JtJ is singular (correlation rcond " + format_double(rc) + " < " + format_double(o.rcond_min) + ")" +
                (which.empty() ? std::string("; the fitted parameters are not separately identified by these taps")
                               : "; the residuals do not depend on " + which + " at the optimum");
    return r;
  }
  r.covariance = r.reduced_chi2 * g.jtj_inv;
  for (std::size_t j = 0; j < p; ++j)
    r.std_errors[j] = std::sqrt(r.covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)));
  r.status = FitStatus::converged;
  r.message = std::string("converged (") +
              (g.info == 1 ? "small step" : g.info == 2 ? "small gradient" : g.gsl_status == GSL_SUCCESS ? "small cost change" : "no further progress at the optimum") +
              ") in " + std::to_string(g.iterations) + " iterations";
  return r;
}

OneStep predict_one_step(const std::string& model, const std::vector<std::pair<std::string, double>>& params,
                         const std::vector<dem::TapSection>& taps, std::size_t i, const FitOptions& o) {
  FitOptions oo = o;
  oo.initial.clear();
  oo.fixed.clear();
  oo.free.clear();
  Setup su = make_setup(model, oo);
  const auto pn = param_names(*su.ev.def);
  for (const auto& [n, v] : params) {
    const int k = find_index(pn, n);
    if (k < 0) throw InvalidArgument("predict_one_step: '" + n + "' is not a parameter of " + model + "; known: " + join(pn));
    su.ev.values[static_cast<std::size_t>(k)] = v;
  }
  su.ev.rest_height = std::isnan(o.rest_height_cm) ? (taps.empty() ? 0.0 : taps.front().com_y_start) : o.rest_height_cm;
  OneStep out;
  if (i < taps.size()) out.tap = taps[i].tap;
  if (!su.ev.defined(taps, i)) return out;
  Eigen::VectorXd p, s;
  su.ev.step(taps, i, p, s);
  out.defined = true;
  out.predicted.resize(static_cast<Eigen::Index>(su.ev.obs.size()));
  out.observed.resize(out.predicted.size());
  for (std::size_t k = 0; k < su.ev.obs.size(); ++k) {
    out.predicted(static_cast<Eigen::Index>(k)) = p(su.ev.obs[k]);
    out.observed(static_cast<Eigen::Index>(k)) = s(su.ev.obs[k]);
  }
  return out;
}

OneStep predict_one_step(const FitResult& fit, const std::vector<dem::TapSection>& taps, std::size_t i) {
  std::vector<std::pair<std::string, double>> params;
  for (std::size_t j = 0; j < fit.names.size(); ++j) params.emplace_back(fit.names[j], fit.params[j]);
  // Parameters the fit held fixed at a value keep it.
  for (const auto& fx : fit.options.fixed) params.push_back(fx);
  FitOptions o = fit.options;
  o.rest_height_cm = fit.rest_height_cm;
  return predict_one_step(fit.model, params, taps, i, o);
}

OneStepError one_step_error(const FitResult& fit, const std::vector<dem::TapSection>& taps) {
  OneStepError e;
  e.observables = fit.observables;
  e.rms.assign(fit.observables.size(), 0.0);
  for (std::size_t i = 0; i < taps.size(); ++i) {
    const OneStep s = predict_one_step(fit, taps, i);
    if (!s.defined) continue;
    ++e.steps;
    for (std::size_t k = 0; k < e.rms.size(); ++k) {
      const double d = s.predicted(static_cast<Eigen::Index>(k)) - s.observed(static_cast<Eigen::Index>(k));
      e.rms[k] += d * d;
    }
  }
  e.rms_scaled.assign(e.rms.size(), 0.0);
  for (std::size_t k = 0; k < e.rms.size(); ++k) {
    e.rms[k] = e.steps ? std::sqrt(e.rms[k] / static_cast<double>(e.steps)) : 0.0;
    e.rms_scaled[k] = k < fit.sigma.size() && fit.sigma[k] > 0.0 ? e.rms[k] / fit.sigma[k] : 0.0;
  }
  return e;
}

double physical_counterpart(const std::string& model, const std::string& param, const FitPhysical& p) {
  const ModelDef& d = model_def(model);
  if (find_index(param_names(d), param) < 0)
    throw InvalidArgument("'" + param + "' is not a parameter of " + model + "; known: " + join(param_names(d)));
  return physical_value(d.kind, param, p);
}

}  // namespace tapdyn::app
