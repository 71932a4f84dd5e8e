// SPDX-License-Identifier: MIT
#include "tapdyn/bihamiltonian/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"

namespace tapdyn::bihamiltonian {

void validate(const CheckOptions& o) {
  if (o.samples < 1) throw InvalidArgument("CheckOptions::samples = " + std::to_string(o.samples) + "; must be >= 1");
  if (o.lambdas.empty()) throw InvalidArgument("CheckOptions::lambdas is empty; give at least one λ");
  for (double l : o.lambdas)
    if (!std::isfinite(l) || l == 0.0)
      throw InvalidArgument("CheckOptions::lambdas contains " + format_double(l) + "; each λ must be finite and nonzero");
}

namespace {
// ratio of a residual to the size of its terms; 0/0 (nothing to sum) counts as exact.
double ratio(double residual, double scale) {
  if (!std::isfinite(residual) || !std::isfinite(scale)) return std::numeric_limits<double>::infinity();
  if (scale == 0.0) return residual == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return residual / scale;
}
}  // namespace

double skew_residual(const PoissonStructure& p, const std::vector<Eigen::VectorXd>& points) {
  double worst = 0.0;
  for (const auto& x : points) {
    const Eigen::MatrixXd m = p.matrix(x);
    const double r = (m + m.transpose()).cwiseAbs().maxCoeff();
    const double s = (m.cwiseAbs() + m.transpose().cwiseAbs()).maxCoeff();
    worst = std::max(worst, ratio(r, s));
  }
  return worst;
}

double jacobi_residual(const PoissonStructure& p, const std::vector<Eigen::VectorXd>& points) {
  double worst = 0.0;
  if (p.constant) return 0.0;  // every ∂P vanishes: each term of the cyclic sum is exactly 0
  for (const auto& x : points) {
    const Eigen::MatrixXd m = p.matrix(x);
    const auto n = m.rows();
    const auto d = derivatives(p, x);
    // D(l, j + n k) = ∂_l P^{jk}; then A = P·D holds A(i, j + n k) = Σ_l P^{il} ∂_l P^{jk},
    // and |P|·|D| the sums of the absolute values of the same terms.
    Eigen::MatrixXd dm(n, n * n);
    for (Eigen::Index l = 0; l < n; ++l)
      dm.row(l) = Eigen::Map<const Eigen::RowVectorXd>(d[static_cast<std::size_t>(l)].data(), n * n);
    const Eigen::MatrixXd a = m * dm;
    const Eigen::MatrixXd s = m.cwiseAbs() * dm.cwiseAbs();
    double rmax = 0.0, smax = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index k = 0; k < n; ++k) {
          // cyclic sum over (i, j, k): A(i, jk) + A(j, ki) + A(k, ij)
          const double r = a(i, j + n * k) + a(j, k + n * i) + a(k, i + n * j);
          const double sc = s(i, j + n * k) + s(j, k + n * i) + s(k, i + n * j);
          rmax = std::max(rmax, std::abs(r));
          smax = std::max(smax, sc);
        }
    worst = std::max(worst, ratio(rmax, smax));
  }
  return worst;
}

double lenard_residual(const PoissonStructure& p0, const PoissonStructure& p1, const Function& hk,
                       const Function& hk1, const std::vector<Eigen::VectorXd>& points) {
  double worst = 0.0;
  for (const auto& x : points) {
    const Eigen::MatrixXd m0 = p0.matrix(x), m1 = p1.matrix(x);
    const Eigen::VectorXd g = gradient(hk, x), g1 = gradient(hk1, x);
    const Eigen::VectorXd r = m1 * g - m0 * g1;
    const Eigen::VectorXd s = m1.cwiseAbs() * g.cwiseAbs() + m0.cwiseAbs() * g1.cwiseAbs();
    worst = std::max(worst, ratio(r.cwiseAbs().maxCoeff(), s.maxCoeff()));
  }
  return worst;
}

double involution_residual(const PoissonStructure& p, const Function& f, const Function& g,
                           const std::vector<Eigen::VectorXd>& points) {
  double worst = 0.0;
  for (const auto& x : points) {
    const Eigen::MatrixXd m = p.matrix(x);
    const Eigen::VectorXd a = gradient(f, x), b = gradient(g, x);
    const double r = a.dot(m * b);
    const double s = a.cwiseAbs().dot(m.cwiseAbs() * b.cwiseAbs());
    worst = std::max(worst, ratio(std::abs(r), s));
  }
  return worst;
}

namespace {
struct Flow {
  const PoissonStructure* p;
  const Function* h;
  void operator()(const Eigen::VectorXd& x, Eigen::VectorXd& dxdt, double /*t*/) const {
    dxdt = p->matrix(x) * gradient(*h, x);
  }
};
}  // namespace

ConservationResult conservation(const PoissonStructure& p, const Function& h, const std::vector<Function>& functions,
                                const Eigen::VectorXd& x0, double dt, double duration) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InvalidArgument("dt = " + format_double(dt) + "; must be > 0");
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw InvalidArgument("duration = " + format_double(duration) + "; must be > 0");
  ConservationResult res;
  const auto steps = static_cast<long long>(std::llround(duration / dt));
  std::vector<double> h0, scale;
  for (const auto& f : functions) {
    h0.push_back(f.value(x0));
    scale.push_back(magnitude(f, x0));
  }
  res.drift.assign(functions.size(), 0.0);
  hamiltonian::GaussLegendre<3> stepper;
  Eigen::VectorXd x = x0;
  const Flow flow{&p, &h};
  res.status = Status::ok;
  for (long long s = 0; s < steps; ++s) {
    const double t = static_cast<double>(s) * dt;
    stepper.do_step(flow, x, t, dt);
    res.steps = s + 1;
    res.time_reached = t + dt;
    if (!x.allFinite()) {
      res.status = Status::non_finite;
      res.message = "state became non-finite at t = " + format_double(t + dt);
      break;
    }
    if (!stepper.converged()) {
      res.status = Status::not_converged;
      res.message = "Gauss-Legendre stage iteration did not converge at step " + std::to_string(s + 1) + " (t = " +
                    format_double(t + dt) + "); reduce dt";
      break;
    }
    for (std::size_t k = 0; k < functions.size(); ++k)
      res.drift[k] = std::max(res.drift[k], ratio(std::abs(functions[k].value(x) - h0[k]), scale[k]));
  }
  return res;
}

namespace {
std::string fname(const CheckedSystem& s, std::size_t i) { return s.functions[i].name; }
std::string sname(std::size_t i) { return "P" + std::to_string(i); }

CheckRow make_row(std::string check, std::string subject, double residual, double tol, std::string origin,
                  bool info = false) {
  CheckRow r{std::move(check), std::move(subject), residual, tol, "", std::move(origin)};
  r.verdict = info ? "INFO" : (residual <= tol ? "PASS" : "FAIL");
  return r;
}

// A structure or function with finite-difference derivatives cannot meet round-off tolerances.
std::pair<double, std::string> algebraic_tolerance(const CheckedSystem& sys, DerivativeSource source) {
  if (source == DerivativeSource::finite_difference)
    return {finite_difference_tolerance, "derived: central differences err by ~eps^(2/3)=4e-11; 1e-6 allows curvature"};
  return {sys.algebraic_tolerance, sys.algebraic_origin};
}
}  // namespace

CheckReport run_checks(const CheckedSystem& sys, const CheckOptions& o) {
  validate(o);
  if (sys.structures.empty() || sys.structures.size() > 2)
    throw InvalidArgument("system '" + sys.name + "' has " + std::to_string(sys.structures.size()) +
                          " Poisson structures; 1 or 2 are checked");
  CheckReport rep;
  rep.system = sys.name;
  std::vector<Eigen::VectorXd> points;
  for (int s = 0; s < o.samples; ++s) points.push_back(sys.sample(o.seed + static_cast<std::uint64_t>(s)));
  std::vector<Eigen::VectorXd> jpoints = points;
  if (sys.max_jacobi_samples > 0 && static_cast<int>(jpoints.size()) > sys.max_jacobi_samples)
    jpoints.resize(static_cast<std::size_t>(sys.max_jacobi_samples));

  for (std::size_t i = 0; i < sys.structures.size(); ++i) {
    const auto& p = sys.structures[i];
    const auto [tol, origin] = algebraic_tolerance(sys, p.source);
    rep.rows.push_back(make_row("skew", sname(i), skew_residual(p, points), roundoff_tolerance,
                                "derived: P is built entry by entry; only round-off can break skewness"));
    std::string info_reason;
    for (const auto& [k, why] : sys.jacobi_info)
      if (static_cast<std::size_t>(k) == i) info_reason = why;
    rep.rows.push_back(make_row("jacobi", sname(i) + "(" + to_string(p.source) + ")", jacobi_residual(p, jpoints), tol,
                                info_reason.empty() ? origin : "not checked: " + info_reason, !info_reason.empty()));
  }
  if (sys.structures.size() == 2) {
    const auto& p0 = sys.structures[0];
    const auto& p1 = sys.structures[1];
    const auto [tol, origin] = algebraic_tolerance(sys, std::max(p0.source, p1.source));
    const bool info = !sys.jacobi_info.empty();
    double worst = 0.0;
    for (double l : o.lambdas) worst = std::max(worst, jacobi_residual(pencil(p0, l, p1), jpoints));
    rep.rows.push_back(make_row("compatibility", "P0+l*P1(" + std::to_string(o.lambdas.size()) + "_lambdas)", worst,
                                tol, info ? "not checked: the Jacobi identity of a part is not checked" : origin, info));
    if (sys.lenard)
      for (std::size_t k = 0; k + 1 < sys.functions.size(); ++k) {
        const auto src = std::max({p0.source, p1.source, sys.functions[k].source, sys.functions[k + 1].source});
        const auto [tl, orig] = algebraic_tolerance(sys, src);
        rep.rows.push_back(make_row("lenard", "P1.d" + fname(sys, k) + "=P0.d" + fname(sys, k + 1),
                                    lenard_residual(p0, p1, sys.functions[k], sys.functions[k + 1], points), tl, orig));
      }
  }
  for (std::size_t s = 0; s < sys.structures.size(); ++s)
    for (std::size_t i = 0; i < sys.functions.size(); ++i)
      for (std::size_t j = i + 1; j < sys.functions.size(); ++j) {
        const bool info = std::find(sys.non_involutive.begin(), sys.non_involutive.end(),
                                    std::pair<int, int>(static_cast<int>(i), static_cast<int>(j))) != sys.non_involutive.end();
        const auto src = std::max({sys.structures[s].source, sys.functions[i].source, sys.functions[j].source});
        const auto [tl, orig] = algebraic_tolerance(sys, src);
        rep.rows.push_back(make_row("involution", "{" + fname(sys, i) + "," + fname(sys, j) + "}_" + sname(s),
                                    involution_residual(sys.structures[s], sys.functions[i], sys.functions[j], points),
                                    tl, info ? "not expected to vanish" : orig, info));
      }
  rep.status = Status::ok;
  if (o.trajectory) {
    const auto c = conservation(sys.structures[static_cast<std::size_t>(sys.flow_structure)],
                                sys.functions[static_cast<std::size_t>(sys.flow_function)], sys.functions, sys.initial,
                                sys.dt, sys.duration);
    rep.steps = c.steps;
    rep.time_reached = c.time_reached;
    if (c.status != Status::ok) {
      rep.status = c.status;
      rep.message = c.message;
    }
    const std::string flow = "|x'=" + sname(static_cast<std::size_t>(sys.flow_structure)) + ".d" +
                             fname(sys, static_cast<std::size_t>(sys.flow_function));
    for (std::size_t k = 0; k < sys.functions.size(); ++k) {
      double tol = conservation_tolerance;
      std::string origin = "issue target; derived: Gauss-Legendre s=3 error C*T*h^6 with h^6 <= 1e-12";
      for (const auto& [idx, t] : sys.conservation_overrides)
        if (static_cast<std::size_t>(idx) == k) std::tie(tol, origin) = t;
      rep.rows.push_back(make_row("conservation", fname(sys, k) + flow, c.drift[k], tol, origin));
    }
  }
  for (const auto& r : rep.rows)
    if (r.verdict == "FAIL") ++rep.failures;
  if (rep.status == Status::ok && rep.failures > 0) rep.message = std::to_string(rep.failures) + " check(s) failed";
  if (rep.status == Status::ok && rep.failures == 0) rep.message = "every check passed";
  return rep;
}

namespace {
// Three significant digits for the screen table (the data file keeps every digit).
std::string short_number(double x) {
  if (!std::isfinite(x)) return format_double(x);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}
}  // namespace

std::string format_report(const CheckReport& report) {
  std::size_t wc = 5, ws = 7;
  for (const auto& r : report.rows) {
    wc = std::max(wc, r.check.size());
    ws = std::max(ws, r.subject.size());
  }
  auto pad = [](std::string s, std::size_t w) {
    s.resize(std::max(w, s.size()), ' ');
    return s;
  };
  std::ostringstream out;
  out << pad("check", wc) << "  " << pad("subject", ws) << "  " << pad("residual", 12) << "  " << pad("tolerance", 10)
      << "  verdict\n";
  for (const auto& r : report.rows)
    out << pad(r.check, wc) << "  " << pad(r.subject, ws) << "  " << pad(short_number(r.residual), 12) << "  "
        << pad(short_number(r.tolerance), 10) << "  " << r.verdict << "\n";
  out << report.system << ": " << report.message;
  if (report.steps > 0) out << " (trajectory: " << report.steps << " steps to t = " << format_double(report.time_reached) << ")";
  out << "\n";
  return out.str();
}

std::string report_body(const CheckReport& report) {
  std::string body;
  for (const auto& r : report.rows) {
    body += r.check + " " + r.subject + " ";
    append_double(body, r.residual);
    body += " ";
    append_double(body, r.tolerance);
    body += " " + r.verdict + "\n";
  }
  return body;
}

void describe(const CheckedSystem& system, const CheckOptions& options, const CheckReport& report, Provenance& p) {
  p.add("system", system.name);
  p.add("description", system.description);
  p.add("dimension", static_cast<long long>(system.dimension));
  for (std::size_t i = 0; i < system.structures.size(); ++i)
    p.add("P" + std::to_string(i), system.structures[i].name + ", derivatives " + to_string(system.structures[i].source));
  std::string fs;
  for (const auto& f : system.functions) fs += (fs.empty() ? "" : ", ") + f.name + " (" + to_string(f.source) + " gradient)";
  p.add("functions", fs);
  p.add("samples", static_cast<long long>(options.samples));
  p.add("seed", static_cast<long long>(options.seed));
  std::string ls;
  for (double l : options.lambdas) ls += (ls.empty() ? "" : " ") + format_double(l);
  p.add("lambdas", ls);
  if (options.trajectory) {
    p.add("integrator", "Gauss-Legendre s = 3 (order 6), fixed step");
    p.add("dt", system.dt);
    p.add("duration", system.duration);
    p.add("steps_done", report.steps);
  }
  p.add("status", std::string(to_string(report.status)));
  p.add("message", report.message);
  p.add("failures", static_cast<long long>(report.failures));
  for (const auto& n : system.notes) p.note(n);
  std::vector<std::string> seen;
  for (const auto& r : report.rows) {
    const std::string line = "tolerance of " + r.check + ": " + r.origin;
    if (std::find(seen.begin(), seen.end(), line) == seen.end()) seen.push_back(line);
  }
  for (const auto& l : seen) p.note(l);
  p.note("residuals: scaled to the sum of the absolute values of the terms (docs/bihamiltonian.md); verdict INFO = reported, not checked");
}

const std::vector<std::string>& report_columns() {
  static const std::vector<std::string> c{"check", "subject", "residual", "tolerance", "verdict"};
  return c;
}

}  // namespace tapdyn::bihamiltonian
