// SPDX-License-Identifier: MIT
#pragma once
/// Periodic orbits of maps: Newton's method on F^p(x) = x, multipliers, stability,
/// and deduplication of orbits found from many seeds.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "tapdyn/core/jacobian.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/wrap.hpp"

namespace tapdyn::analysis {

/// Linear stability of a periodic orbit from its multipliers μ_i.
enum class Stability : int {
  sink = 0,      ///< all |μ| < 1
  source = 1,    ///< all |μ| > 1
  saddle = 2,    ///< some inside, some outside the unit circle
  neutral = 3,   ///< some |μ| = 1 (elliptic if a complex pair): linear stability undecided
};
std::string_view to_string(Stability s);

/// Options of `periodic_orbit`.
struct PeriodicOptions {
  int period = 1;                 ///< p >= 1
  int max_iterations = 50;        ///< Newton iterations before giving up
  double tolerance = 1e-13;       ///< stop when |F^p(x) − x|∞ <= tolerance·(1 + |x|∞)
  double unit_circle_tol = 1e-9;  ///< |μ| within this of 1 counts as neutral
};
void validate(const PeriodicOptions& o);

/// A periodic orbit with its multipliers.
template <class State>
struct PeriodicOrbit {
  Status status = Status::not_run;
  std::string message;
  std::vector<State> points;                   ///< x_0 … x_{p−1}, x_{i+1} = F(x_i)
  int period = 0;                              ///< minimal period (divides the requested p)
  Eigen::VectorXcd multipliers;                ///< eigenvalues of D F^p(x_0), sorted by decreasing modulus
  Stability stability = Stability::neutral;
  double residual = 0.0;                       ///< |F^p(x_0) − x_0|∞ (circle coordinates modulo their period)
  int iterations = 0;                          ///< Newton iterations used
};

/// Signed difference a − b of circle coordinates, reduced to [−P/2, P/2) (plain a − b for P = 0).
inline double circle_difference(double a, double b, double period) {
  double d = a - b;
  if (period > 0.0) d -= period * std::floor(d / period + 0.5);
  return d;
}

/// Stability class of a set of multipliers.
Stability classify(const Eigen::VectorXcd& multipliers, double unit_circle_tol);

/// Eigenvalues of a real square matrix, sorted by decreasing modulus (then argument).
Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& m);

/// F^p(x) and the product of Jacobians along the orbit, D F^p(x) = J(x_{p−1}) ⋯ J(x_0).
template <iterated_map M>
std::pair<state_t<M>, jacobian_t<M>> iterate_with_jacobian(const M& m, const state_t<M>& x0, int p) {
  state_t<M> x = x0;
  jacobian_t<M> d = jacobian_t<M>::Identity();
  for (int i = 0; i < p; ++i) {
    d = jacobian(m, x) * d;
    x = m(x);
  }
  return {x, d};
}

/// G(x) = F^p(x) − x with circle coordinates compared modulo their periods.
template <iterated_map M>
state_t<M> periodic_residual(const M& m, const state_t<M>& x, const state_t<M>& fx) {
  const state_t<M> per = periods_of(m);
  state_t<M> g;
  for (int i = 0; i < x.size(); ++i) g(i) = circle_difference(fx(i), x(i), per(i));
  return g;
}

/// Completes an orbit from a solution x0 of F^p(x) = x: points, minimal period, multipliers, class.
template <iterated_map M>
PeriodicOrbit<state_t<M>> describe_orbit(const M& m, const state_t<M>& x0, int p, const PeriodicOptions& o) {
  PeriodicOrbit<state_t<M>> r;
  const state_t<M> per = periods_of(m);
  state_t<M> x = x0;
  r.points.push_back(x);
  int minimal = p;
  for (int i = 1; i <= p; ++i) {
    x = m(x);
    // The smallest q with F^q(x0) = x0 (to the Newton tolerance, scaled) is the minimal period.
    if (i < p && minimal == p && p % i == 0 &&
        wrapped_distance(x, x0, per) <= 1e3 * o.tolerance * (1.0 + x0.cwiseAbs().maxCoeff())) {
      minimal = i;
    }
    if (i < p) r.points.push_back(x);
  }
  r.points.resize(static_cast<std::size_t>(minimal));
  r.period = minimal;
  const auto [fx, d] = iterate_with_jacobian(m, x0, minimal);
  r.residual = periodic_residual(m, x0, fx).cwiseAbs().maxCoeff();
  r.multipliers = sorted_eigenvalues(d);
  r.stability = classify(r.multipliers, o.unit_circle_tol);
  r.status = Status::ok;
  return r;
}

/// Newton's method on G(x) = F^p(x) − x from `guess`, with DG = D F^p − I from the
/// (analytic or finite-difference) Jacobians. Statuses: not_converged (iteration limit),
/// non_finite (orbit left the map's domain or DG singular).
template <iterated_map M>
PeriodicOrbit<state_t<M>> periodic_orbit(const M& m, const state_t<M>& guess, const PeriodicOptions& o = {}) {
  validate(o);
  using State = state_t<M>;
  PeriodicOrbit<State> r;
  State x = guess;
  for (int it = 0; it <= o.max_iterations; ++it) {
    const auto [fx, d] = iterate_with_jacobian(m, x, o.period);
    if (!fx.allFinite() || !d.allFinite()) {
      r.status = Status::non_finite;
      r.message = "orbit of the Newton iterate is not finite (iteration " + std::to_string(it) + ")";
      return r;
    }
    const State g = periodic_residual(m, x, fx);
    if (g.cwiseAbs().maxCoeff() <= o.tolerance * (1.0 + x.cwiseAbs().maxCoeff())) {
      // Wrap circle coordinates into their fundamental domain.
      const State per = periods_of(m);
      for (int i = 0; i < x.size(); ++i)
        if (per(i) > 0) x(i) = wrap(x(i), per(i));
      r = describe_orbit(m, x, o.period, o);
      r.iterations = it;
      return r;
    }
    if (it == o.max_iterations) break;
    const jacobian_t<M> dg = d - jacobian_t<M>::Identity();
    const Eigen::FullPivLU<jacobian_t<M>> lu(dg);
    if (!lu.isInvertible()) {
      r.status = Status::non_finite;
      r.message = "D F^p − I is singular at Newton iteration " + std::to_string(it) +
                  " (a multiplier equals 1: fold or neutral direction)";
      return r;
    }
    x -= lu.solve(g);
  }
  r.status = Status::not_converged;
  r.message = "Newton did not converge in " + std::to_string(o.max_iterations) + " iterations";
  return r;
}

/// True if orbit `a` and orbit `b` are the same set of points (to `tol`, circle-aware).
template <class State>
bool same_orbit(const PeriodicOrbit<State>& a, const PeriodicOrbit<State>& b, const State& periods, double tol) {
  if (a.period != b.period) return false;
  for (const auto& p : a.points)
    if (wrapped_distance(p, b.points.front(), periods) <= tol * (1.0 + p.cwiseAbs().maxCoeff())) return true;
  return false;
}

/// All distinct orbits of minimal period exactly `o.period` reached by Newton from `seeds`.
template <iterated_map M>
std::vector<PeriodicOrbit<state_t<M>>> periodic_orbits(const M& m, const std::vector<state_t<M>>& seeds,
                                                        const PeriodicOptions& o = {}) {
  std::vector<PeriodicOrbit<state_t<M>>> found;
  const state_t<M> per = periods_of(m);
  Progress progress("seeds", static_cast<long long>(seeds.size()));
  for (const auto& s : seeds) {
    progress.advance();
    auto r = periodic_orbit(m, s, o);
    if (r.status != Status::ok || r.period != o.period) continue;
    bool dup = false;
    // 1e-8 relative: Newton converges to 1e-13, so copies of one orbit agree far better,
    // while distinct orbits of a map are separated by much more.
    for (const auto& f : found) dup = dup || same_orbit(f, r, per, 1e-8);
    if (!dup) found.push_back(std::move(r));
  }
  return found;
}

}  // namespace tapdyn::analysis
