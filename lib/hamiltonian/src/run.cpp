// SPDX-License-Identifier: MIT
#include "tapdyn/hamiltonian/run.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/hamiltonian/configurations.hpp"
#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

namespace tapdyn::hamiltonian {

namespace {

using CM = CompositionMethod;
constexpr CM compositions[] = {CM::yoshida4, CM::suzuki4, CM::yoshida6, CM::kahan_li6, CM::yoshida8, CM::kahan_li8};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Every scheme's name, and which systems take it.
std::vector<std::string> general_schemes() {
  std::vector<std::string> v{"gauss4", "midpoint", "gauss6"};
  for (CM m : compositions)
    if (m == CM::yoshida4 || m == CM::suzuki4 || m == CM::yoshida6) v.push_back("midpoint-" + std::string(to_string(m)));
  v.push_back("rk4");
  v.push_back("dopri5");
  return v;
}

struct Scheme {
  int order = 0;
  bool symplectic = false;
  std::string reference;
};

template <class Sys, class Stepper>
IntegrateResult go(const Sys& s, Stepper st, const Eigen::VectorXd& z0, const IntegrateOptions& o) {
  return integrate(s, st, z0, o);
}

template <class Sys>
IntegrateResult dispatch(const Sys& s, const std::string& name, const Eigen::VectorXd& z0, const IntegrateOptions& o,
                         Scheme& info) {
  const std::string hlw = "E. Hairer, C. Lubich, G. Wanner, Geometric Numerical Integration, 2nd ed. (Springer 2006)";
  auto comp_ref = [](CM m) {
    switch (m) {
      case CM::yoshida4:
      case CM::yoshida6:
      case CM::yoshida8: return std::string("H. Yoshida, Phys. Lett. A 150, 262 (1990)");
      case CM::suzuki4: return std::string("M. Suzuki, Phys. Lett. A 146, 319 (1990)");
      case CM::kahan_li6:
      case CM::kahan_li8: return std::string("W. Kahan, R.-C. Li, Math. Comp. 66, 1089 (1997)");
    }
    return std::string();
  };
  if (name == "midpoint") { info = {2, true, hlw}; return go(s, GaussLegendre<1>{}, z0, o); }
  if (name == "gauss4") { info = {4, true, hlw}; return go(s, GaussLegendre<2>{}, z0, o); }
  if (name == "gauss6") { info = {6, true, hlw}; return go(s, GaussLegendre<3>{}, z0, o); }
  if (name == "rk4") { info = {4, false, "classical Runge-Kutta; Hairer, Norsett, Wanner, Solving ODEs I"}; return go(s, RungeKutta4{}, z0, o); }
  if (name == "dopri5") { info = {5, false, "J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6, 19 (1980) (Boost.Odeint)"}; return go(s, DormandPrince5{}, z0, o); }
  for (CM m : compositions) {
    const std::string tag(to_string(m));
    if (name == "midpoint-" + tag && (m == CM::yoshida4 || m == CM::suzuki4 || m == CM::yoshida6)) {
      info = {composition_order(m), true, comp_ref(m) + "; " + hlw};
      return go(s, Composition<ImplicitMidpoint>{m}, z0, o);
    }
  }
  if constexpr (separable_system<Sys>) {
    if (name == "verlet") { info = {2, true, "L. Verlet, Phys. Rev. 159, 98 (1967)"}; return go(s, DriftKick{}, z0, o); }
    if (name == "pefrl") {
      info = {4, true, "I. P. Omelyan, I. M. Mryglod, R. Folk, Comput. Phys. Commun. 146, 188 (2002)"};
      return go(s, DriftKick{pefrl_coefficients()}, z0, o);
    }
    if (name == "blanes-moan-s6") {
      info = {4, true, "S. Blanes, P. C. Moan, J. Comput. Appl. Math. 142, 313 (2002)"};
      return go(s, DriftKick{blanes_moan_s6_coefficients()}, z0, o);
    }
    if (name == "mclachlan") {
      info = {4, true, "R. I. McLachlan, SIAM J. Sci. Comput. 16, 151 (1995) (Boost.Odeint symplectic_rkn_sb3a_mclachlan)"};
      return go(s, McLachlanRkn{}, z0, o);
    }
    for (CM m : compositions)
      if (name == "verlet-" + std::string(to_string(m))) {
        info = {composition_order(m), true, comp_ref(m)};
        return go(s, Composition<DriftKick>{m}, z0, o);
      }
  } else {
    if (name == "pair") { info = {2, true, "R. I. McLachlan, G. R. W. Quispel, Acta Numerica 11, 341 (2002)"}; return go(s, PairSplitting{}, z0, o); }
    for (CM m : compositions)
      if (name == "pair-" + std::string(to_string(m))) {
        info = {composition_order(m), true, comp_ref(m)};
        return go(s, Composition<PairSplitting>{m}, z0, o);
      }
  }
  TAPDYN_ASSERT(false);  // resolve() checked the name
  return {};
}

using System = std::variant<PointVortices, PointMagnets, BecVortices>;

struct Built {
  System system;
  Eigen::VectorXd z0;
};

Built build(const RunConfig& c) {
  CaseFile cf;
  if (!c.case_file.empty()) cf = read_case_file(c.case_file);
  Configuration conf;
  const bool magnets = c.system == "magnets";
  const int d = magnets ? c.space_dimension : 2;
  if (!c.config.empty()) {
    if (magnets && c.config.rfind("line:", 0) == 0) {
      const long long n = parse_integer(c.config.substr(5), "--config line:N");
      if (n < 1 || n > 1000000) throw InvalidArgument("--config " + c.config + ": N must be in 1..1000000");
      if (c.space_dimension != 1) throw InvalidArgument("--config line:N needs --space-dimension 1");
      conf.gamma.assign(static_cast<std::size_t>(n), 1.0);
      conf.z = Eigen::VectorXd::LinSpaced(n, -0.5 * static_cast<double>(n - 1), 0.5 * static_cast<double>(n - 1));
    } else {
      if (magnets && c.space_dimension != 2)
        throw InvalidArgument("--config " + c.config + " for magnets needs --space-dimension 2 (or use line:N)");
      conf = builtin_configuration(c.config, static_cast<std::uint64_t>(c.seed));
      if (c.system == "bec") conf.z *= 0.5 * c.radius;  // keep the vortices well inside R
    }
  } else {
    if (cf.gamma.empty()) throw InvalidArgument("no initial data: give --config or a case file with gamma, x, y");
    const std::size_t n = cf.gamma.size();
    conf.gamma = cf.gamma;
    const std::size_t need = n * static_cast<std::size_t>(magnets ? d : 1);
    if (cf.x.size() != need)
      throw InvalidArgument("case file '" + c.case_file + "': x has " + std::to_string(cf.x.size()) + " values; need " +
                            std::to_string(need));
    if (magnets) {
      if (!cf.y.empty() && cf.y.size() != need)
        throw InvalidArgument("case file '" + c.case_file + "': y (velocities) has " + std::to_string(cf.y.size()) +
                              " values; need " + std::to_string(need) + " or none");
      conf.z = Eigen::Map<const Eigen::VectorXd>(cf.x.data(), static_cast<Eigen::Index>(need));
    } else {
      if (cf.y.size() != n)
        throw InvalidArgument("case file '" + c.case_file + "': y has " + std::to_string(cf.y.size()) +
                              " values; need " + std::to_string(n));
      conf.z.resize(static_cast<Eigen::Index>(2 * n));
      for (std::size_t k = 0; k < n; ++k) {
        conf.z(static_cast<Eigen::Index>(2 * k)) = cf.x[k];
        conf.z(static_cast<Eigen::Index>(2 * k + 1)) = cf.y[k];
      }
    }
  }
  Built b;
  if (magnets) {
    PointMagnets m{conf.gamma, c.space_dimension, c.trap};
    validate(m);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(m.dimension());
    if (conf.z.size() != m.n_positions())
      throw InvalidArgument("initial positions have " + std::to_string(conf.z.size()) + " values; the magnets need " +
                            std::to_string(m.n_positions()));
    z.head(m.n_positions()) = conf.z;
    if (c.config.empty() && !cf.y.empty())
      z.tail(m.n_positions()) = Eigen::Map<const Eigen::VectorXd>(cf.y.data(), m.n_positions());
    b.system = m;
    b.z0 = z;
  } else if (c.system == "bec") {
    BecVortices s{{conf.gamma, c.kirchhoff_units}, c.omega0, c.radius};
    validate(s);
    b.system = s;
    b.z0 = conf.z;
  } else {
    PointVortices s{conf.gamma, c.kirchhoff_units};
    validate(s);
    b.system = s;
    b.z0 = conf.z;
  }
  return b;
}

std::vector<std::string> state_columns(const RunConfig& c, int n) {
  std::vector<std::string> v;
  if (c.system == "magnets") {
    const char* ax[] = {"x", "y", "z"};
    for (const char* kind : {"", "v"})
      for (int k = 1; k <= n; ++k)
        for (int a = 0; a < c.space_dimension; ++a)
          v.push_back(std::string(kind) + ax[a] + std::to_string(k));
  } else {
    for (int k = 1; k <= n; ++k) {
      v.push_back("x" + std::to_string(k));
      v.push_back("y" + std::to_string(k));
    }
  }
  return v;
}

double scale_linear(const RunOutput& o) {
  const auto& z = o.result.states.front();
  double s = 0.0;
  const bool magnets = o.config.system == "magnets";
  const int n = static_cast<int>(o.gamma.size());
  const int d = magnets ? o.config.space_dimension : 2;
  for (int k = 0; k < n; ++k) {
    const Eigen::Index off = magnets ? static_cast<Eigen::Index>(n * d + k * d) : 2 * k;
    s += std::abs(o.gamma[static_cast<std::size_t>(k)]) * z.segment(off, d).norm();
  }
  return s > 0.0 ? s : 1.0;
}
double scale_angular(const RunOutput& o) {
  const auto& z = o.result.states.front();
  double s = 0.0;
  const bool magnets = o.config.system == "magnets";
  const int n = static_cast<int>(o.gamma.size());
  const int d = magnets ? o.config.space_dimension : 2;
  for (int k = 0; k < n; ++k) {
    const double g = std::abs(o.gamma[static_cast<std::size_t>(k)]);
    if (magnets) s += g * z.segment(k * d, d).norm() * z.segment(n * d + k * d, d).norm();
    else s += g * z.segment(2 * k, 2).squaredNorm();
  }
  return s > 0.0 ? s : 1.0;
}

double norm3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

std::vector<std::string> scheme_names(const std::string& system) {
  std::vector<std::string> v = general_schemes();
  if (system == "magnets") {
    for (const char* s : {"verlet", "pefrl", "blanes-moan-s6", "mclachlan"}) v.emplace_back(s);
    for (CM m : compositions) v.push_back("verlet-" + std::string(to_string(m)));
  } else {
    v.emplace_back("pair");
    for (CM m : compositions) v.push_back("pair-" + std::string(to_string(m)));
  }
  return v;
}

RunConfig resolve(const RunConfig& in) {
  RunConfig c = in;
  if (!c.case_file.empty()) {
    const CaseFile cf = read_case_file(c.case_file);
    if (c.system.empty()) c.system = cf.system;
    if (c.scheme.empty()) c.scheme = cf.scheme;
    if (c.config.empty()) c.config = cf.config;
    if (!c.dt_given && cf.dt != 0.0) c.integrate.dt = cf.dt;
    if (!c.steps_given && cf.steps != 0) c.integrate.steps = cf.steps;
    if (cf.kirchhoff_units) c.kirchhoff_units = true;
    if (c.omega0 == 1.0) c.omega0 = cf.omega0;
    if (c.radius == 1.0) c.radius = cf.radius;
    if (c.trap == 0.0) c.trap = cf.trap;
    if (c.space_dimension == 1) c.space_dimension = cf.space_dimension;
  }
  if (c.system.empty()) c.system = "vortices";
  if (c.system != "vortices" && c.system != "magnets" && c.system != "bec")
    throw InvalidArgument("unknown system '" + c.system + "'; known: vortices, magnets, bec");
  const auto names = scheme_names(c.system);
  if (c.scheme.empty()) c.scheme = names.front();
  if (std::find(names.begin(), names.end(), c.scheme) == names.end())
    throw InvalidArgument("unknown scheme '" + c.scheme + "' for system " + c.system + "; known: " + join(names));
  if (c.system == "magnets") validate(PointMagnets{{1.0}, c.space_dimension, c.trap});
  if (c.system == "bec") validate(BecVortices{{{1.0}, false}, c.omega0, c.radius});
  if (c.config.empty() && c.case_file.empty()) c.config = c.system == "magnets" ? "line:3" : "ngon:3";
  validate(c.integrate);
  if (c.seed < 0) throw InvalidArgument("--seed = " + std::to_string(c.seed) + "; must be >= 0");
  // Every remaining check of the data, before any output is opened.
  const Built b = build(c);
  std::visit(
      [&](const auto& s) {
        if (auto bad = singularity(s, b.z0)) throw InvalidArgument("initial state: " + *bad);
      },
      b.system);
  return c;
}

RunOutput run(const RunConfig& c) {
  const Built b = build(c);
  RunOutput out;
  out.config = c;
  Scheme info;
  std::visit(
      [&](const auto& s) {
        out.result = dispatch(s, c.scheme, b.z0, c.integrate, info);
        out.conserved = conserved(s);
        out.gamma = c.system == "magnets" ? std::get<PointMagnets>(b.system).gamma
                                          : (c.system == "bec" ? std::get<BecVortices>(b.system).vortices.gamma
                                                               : std::get<PointVortices>(b.system).gamma);
      },
      b.system);
  out.order = info.order;
  out.symplectic = info.symplectic;
  out.state_columns = state_columns(c, static_cast<int>(out.gamma.size()));
  out.references.push_back(info.reference);
  if (c.system == "magnets") out.references.emplace_back("point magnets: D. Blackmore et al. (paper ref. 40), eq. 11");
  else out.references.emplace_back("point vortices: H. Aref, Phys. Fluids 22, 393 (1979)");
  if (c.system == "bec") out.references.emplace_back("BEC precession: A. L. Fetter, A. A. Svidzinsky, J. Phys. Condens. Matter 13, R135 (2001)");
  return out;
}

namespace {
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
  if (c.system != "magnets") p.add("kirchhoff_units", std::string(c.kirchhoff_units ? "true" : "false"));
  if (c.system == "bec") {
    p.add("omega0", c.omega0);
    p.add("radius", c.radius);
  }
  if (c.system == "magnets") {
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

std::vector<std::string> impulse_columns(const RunConfig& c) {
  if (c.system != "magnets") return {"P_x", "P_y", "I"};
  if (c.space_dimension == 1) return {"p_x"};
  if (c.space_dimension == 2) return {"p_x", "p_y", "L_z"};
  return {"p_x", "p_y", "p_z", "L_x", "L_y", "L_z"};
}
void append_impulses(std::string& row, const RunConfig& c, const Invariants& inv) {
  auto add = [&row](double x) {
    row += ' ';
    append_double(row, x);
  };
  if (c.system != "magnets") {
    add(inv.linear[0]);
    add(inv.linear[1]);
    add(inv.angular[0]);
  } else if (c.space_dimension == 1) {
    add(inv.linear[0]);
  } else if (c.space_dimension == 2) {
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
  for (const auto& s : impulse_columns(o.config)) cols.push_back(s);
  for (const auto& s : o.state_columns) cols.push_back(s);
  std::string text = table_header(p, cols);
  for (std::size_t i = 0; i < o.result.times.size(); ++i) {
    append_double(text, o.result.times[i]);
    text += ' ';
    append_double(text, o.result.invariants[i].energy);
    append_impulses(text, o.config, o.result.invariants[i]);
    for (Eigen::Index j = 0; j < o.result.states[i].size(); ++j) {
      text += ' ';
      append_double(text, o.result.states[i](j));
    }
    text += '\n';
  }
  file.write(text);
}

InvariantErrors invariant_errors(const RunOutput& o) {
  InvariantErrors e;
  const auto& inv = o.result.invariants;
  if (inv.empty()) return e;
  const double h0 = inv.front().energy;
  const double hs = h0 != 0.0 ? std::abs(h0) : 1.0;
  const double ls = scale_linear(o), as = scale_angular(o);
  for (std::size_t i = 0; i < inv.size(); ++i) {
    e.t.push_back(o.result.times[i]);
    e.energy.push_back((inv[i].energy - h0) / hs);
    e.linear.push_back(norm3(inv[i].linear, inv.front().linear) / ls);
    e.angular.push_back(norm3(inv[i].angular, inv.front().angular) / as);
  }
  return e;
}

InvariantSummary summarise(const RunOutput& o, const InvariantErrors& e, double tolerance) {
  InvariantSummary s;
  // The configured run is [0, 10T]; T from the configuration, so a run that failed early
  // still has the right [0, T] window.
  const double t1 = 0.1 * static_cast<double>(o.config.integrate.steps) * o.config.integrate.dt;
  double st = 0, se = 0, stt = 0, ste = 0;
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    const double a = std::abs(e.energy[i]);
    if (std::abs(e.t[i]) <= std::abs(t1) * (1.0 + 1e-12)) s.max_energy_T = std::max(s.max_energy_T, a);
    s.max_energy_10T = std::max(s.max_energy_10T, a);
    if (o.conserved.linear) s.max_linear = std::max(s.max_linear, e.linear[i]);
    if (o.conserved.angular) s.max_angular = std::max(s.max_angular, e.angular[i]);
    st += e.t[i];
    se += e.energy[i];
    stt += e.t[i] * e.t[i];
    ste += e.t[i] * e.energy[i];
  }
  const double n = static_cast<double>(e.t.size());
  const double den = n * stt - st * st;
  s.slope = den != 0.0 ? (n * ste - st * se) / den : 0.0;
  s.ratio = s.max_energy_T > 0.0 ? s.max_energy_10T / s.max_energy_T : (s.max_energy_10T > 0.0 ? HUGE_VAL : 1.0);
  s.pass = o.result.status == Status::ok && s.max_energy_10T <= tolerance && s.max_linear <= tolerance &&
           s.max_angular <= tolerance;
  return s;
}

void write_invariant_errors(const RunOutput& o, const InvariantErrors& e, const InvariantSummary& s, Provenance p,
                            AtomicFile& file) {
  describe(o, p);
  p.add("max_rel_dH_T", s.max_energy_T);
  p.add("max_rel_dH_10T", s.max_energy_10T);
  p.add("ratio_10T_T", s.ratio);
  p.add("secular_slope", s.slope);
  p.add("max_rel_linear_impulse", s.max_linear);
  p.add("max_rel_angular_impulse", s.max_angular);
  p.note("columns: relative errors dH/H (signed), |dP|/sum|g||z0|, |dL|/sum|g||z0|^2 (see docs/hamiltonian.md)");
  std::string text = table_header(p, {"t", "rel_dH", "rel_dlinear", "rel_dangular"});
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    append_double(text, e.t[i]);
    for (double x : {e.energy[i], e.linear[i], e.angular[i]}) {
      text += ' ';
      append_double(text, x);
    }
    text += '\n';
  }
  file.write(text);
}

std::string invariant_report(const RunOutput& o, const InvariantSummary& s, double tolerance) {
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

void plot_trajectory(const std::string& data, const std::string& png, const RunOutput& o) {
  const std::string q = gnuplot_quote(data);
  const int n = static_cast<int>(o.gamma.size());
  const int first_state = 3 + static_cast<int>(impulse_columns(o.config).size());
  const bool planar = o.config.system != "magnets" || o.config.space_dimension >= 2;
  const int d = o.config.system == "magnets" ? o.config.space_dimension : 2;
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

}  // namespace tapdyn::hamiltonian
