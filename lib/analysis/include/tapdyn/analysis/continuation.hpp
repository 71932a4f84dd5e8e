// SPDX-License-Identifier: MIT
#pragma once
/// Pseudo-arclength continuation of periodic orbits of one-parameter map families, with
/// detection and location of folds (LP), flips (PD), Neimark–Sacker points (NS) and border
/// collisions (BC) of piecewise-smooth maps, and branch switching along period-doubling cascades.
///
/// Method: Keller's pseudo-arclength continuation (H. B. Keller, in Applications of
/// Bifurcation Theory, Academic Press 1977); test functions as in Kuznetsov, Elements of
/// Applied Bifurcation Theory (3rd ed., Springer 2004), ch. 10: ψ_LP = dμ/ds (the tangent's
/// parameter component), ψ_PD = det(M + I), ψ_NS = Π_{i<j}(μ_iμ_j − 1) with a complex pair,
/// M = D F^p. Zeros are located by Brent's method (GSL) on the arclength.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tapdyn/analysis/periodic.hpp"
#include "tapdyn/core/root.hpp"
#include "tapdyn/core/error.hpp"
#include <algorithm>

namespace tapdyn::analysis {

/// Options of `continue_orbit`.
struct ContinuationOptions {
  int period = 1;                  ///< period p of the orbit continued
  double step = 1e-2;              ///< initial pseudo-arclength step (state and parameter units)
  double min_step = 1e-12;         ///< step-size floor: below it the branch stops (status not_converged)
  double max_step = 0.05;          ///< largest step, times (1 + max|x_i|)
  int max_points = 20000;          ///< points per branch before stopping
  int newton_iterations = 10;      ///< corrector iterations per step
  double tolerance = 1e-12;        ///< corrector: |F^p(x) − x|∞ <= tolerance·(1 + |x|∞)
  double locate_tolerance = 1e-11; ///< events are located to this in arclength (hence in the parameter)
  int direction = 1;               ///< initial direction of the parameter: +1 up, −1 down
  int max_period = 0;              ///< switch branches at flips while the period stays <= this (0: off)
  double unit_circle_tol = 1e-9;   ///< |μ| within this of 1 counts as neutral
  double escape_radius = 1e6;      ///< a branch whose orbit leaves max|x_i| <= this ends (status escaped)
};
void validate(const ContinuationOptions& o);

template <class V>
void visit_fields(ContinuationOptions& o, V&& v) {
  v("period", o.period, "period of the orbit to continue");
  v("step", o.step, "initial pseudo-arclength step");
  v("min_step", o.min_step, "step-size floor (the branch stops below it)");
  v("max_step", o.max_step, "largest pseudo-arclength step");
  v("max_points", o.max_points, "points per branch before stopping");
  v("newton_iterations", o.newton_iterations, "corrector iterations per step");
  v("tolerance", o.tolerance, "corrector tolerance on |F^p(x) - x| (relative)");
  v("locate_tolerance", o.locate_tolerance, "events are located to this in the arclength");
  v("max_period", o.max_period, "follow period doublings up to this period (0: no branch switching)");
}

/// Kinds of events on a branch.
enum class EventType : int { fold = 0, flip = 1, neimark_sacker = 2, border_collision = 3 };
/// Label used in files: LP, PD, NS, BC.
std::string_view to_string(EventType e);

/// A located event.
struct Event {
  EventType type = EventType::fold;
  double parameter = 0.0;
  Eigen::VectorXd point;         ///< first orbit point at the event
  Eigen::VectorXcd multipliers;  ///< multipliers there
  int period = 1;
  int branch = 0;                ///< index of the branch it lies on
  int point_index = 0;           ///< index of the branch point carrying its label
};

/// One point of a branch.
struct BranchPoint {
  double parameter = 0.0;
  Eigen::VectorXd x;             ///< first point of the orbit
  Eigen::VectorXcd multipliers;  ///< sorted by decreasing modulus
  Stability stability = Stability::neutral;
  int event = -1;                ///< index into ContinuationResult::events, or −1
};

/// A branch of period-p orbits.
struct Branch {
  int period = 1;
  int parent = -1;  ///< branch it was switched from at a flip, or −1
  Status status = Status::not_run;
  std::string message;  ///< why it ended
  std::vector<BranchPoint> points;
};

/// All branches computed, the events on them and the period-doubling cascade.
struct ContinuationResult {
  Status status = Status::not_run;  ///< ok if every branch ended at the interval's end
  std::string message;
  std::vector<Branch> branches;
  std::vector<Event> events;
  std::vector<double> cascade;      ///< flip parameters of periods p, 2p, 4p, … (branch switching)
  std::vector<double> feigenbaum;   ///< (c_k − c_{k−1})/(c_{k+1} − c_k) from the cascade
};

namespace detail {
/// Works on one family and one period: corrections, tangents and test functions.
template <map_family F>
struct Continuer {
  using M = std::decay_t<decltype(std::declval<const F&>()(0.0))>;
  using State = state_t<M>;
  static constexpr int d = dimension_v<M>;
  using Vec = Eigen::Matrix<double, d + 1, 1>;
  using Mat = Eigen::Matrix<double, d + 1, d + 1>;

  const F& family;
  int p;
  const ContinuationOptions& o;

  static State head(const Vec& u) { return u.template head<d>(); }
  static Vec join(const State& x, double mu) {
    Vec u;
    u.template head<d>() = x;
    u(d) = mu;
    return u;
  }

  /// G(u) = F^p_μ(x) − x and its Jacobian [D_x G, D_μ G]. D_μ F^p follows the orbit by the
  /// chain rule, w_{k+1} = J(x_k) w_k + ∂_μF(x_k), with the one-step ∂_μF by central
  /// differences (h = ∛ε·max(1, |μ|), error ~ε^(2/3)): differencing F^p itself would fail
  /// for long periods, whose dependence on μ varies on scales far below h.
  bool residual(const Vec& u, State& g, Eigen::Matrix<double, d, d + 1>& dg, jacobian_t<M>* monodromy = nullptr) const {
    const State x0 = head(u);
    const double mu = u(d);
    const M m = family(mu);
    const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(mu));
    const M mp = family(mu + h), mm = family(mu - h);
    const State per = periods_of(m);
    State x = x0, w = State::Zero();
    jacobian_t<M> dx = jacobian_t<M>::Identity();
    for (int k = 0; k < p; ++k) {
      const jacobian_t<M> j = jacobian(m, x);
      const State fp = mp(x), fm = mm(x);
      State dmu;
      for (int i = 0; i < d; ++i) dmu(i) = circle_difference(fp(i), fm(i), per(i)) / (2 * h);
      w = j * w + dmu;
      dx = j * dx;
      x = m(x);
    }
    if (!x.allFinite() || !dx.allFinite() || !w.allFinite()) return false;
    if (x0.cwiseAbs().maxCoeff() > o.escape_radius) return false;
    g = periodic_residual(m, x0, x);
    dg.template leftCols<d>() = dx - jacobian_t<M>::Identity();
    dg.col(d) = w;
    if (monodromy) *monodromy = dx;
    return true;
  }

  /// Unit tangent at u, oriented so that tangent·t_ref > 0.
  bool tangent(const Vec& u, const Vec& t_ref, Vec& t) const {
    State g;
    Eigen::Matrix<double, d, d + 1> dg;
    if (!residual(u, g, dg)) return false;
    Mat a;
    a.template topRows<d>() = dg;
    a.row(d) = t_ref.transpose();
    Vec rhs = Vec::Zero();
    rhs(d) = 1.0;
    const Eigen::FullPivLU<Mat> lu(a);
    if (!lu.isInvertible()) return false;
    t = lu.solve(rhs);
    t.normalize();
    if (t.dot(t_ref) < 0) t = -t;
    return t.allFinite();
  }

  /// Newton on {G(u) = 0, n·(u − u0) = c}; returns false on failure.
  bool correct(Vec& u, const Vec& n, const Vec& u0, double c) const {
    for (int it = 0; it < o.newton_iterations; ++it) {
      State g;
      Eigen::Matrix<double, d, d + 1> dg;
      if (!residual(u, g, dg)) return false;
      const double constraint = n.dot(u - u0) - c;
      const double scale = 1.0 + head(u).cwiseAbs().maxCoeff();
      if (g.cwiseAbs().maxCoeff() <= o.tolerance * scale && std::abs(constraint) <= o.tolerance * scale && it > 0) {
        return true;
      }
      Mat a;
      a.template topRows<d>() = dg;
      a.row(d) = n.transpose();
      Vec rhs;
      rhs.template head<d>() = g;
      rhs(d) = constraint;
      const Eigen::FullPivLU<Mat> lu(a);
      if (!lu.isInvertible()) return false;
      const Vec du = lu.solve(rhs);
      u -= du;
      if (!u.allFinite()) return false;
      if (du.cwiseAbs().maxCoeff() <= 1e-15 * (1.0 + u.cwiseAbs().maxCoeff())) {
        if (residual(u, g, dg) && g.cwiseAbs().maxCoeff() <= o.tolerance * scale) return true;
      }
    }
    return false;
  }

  /// Point on the branch at arclength s from (u0, t0).
  bool point_at(const Vec& u0, const Vec& t0, double s, Vec& u) const {
    u = u0 + s * t0;
    return correct(u, t0, u0, s);
  }

  /// Multipliers, stability, test functions and piece labels at a branch point.
  struct Probe {
    BranchPoint bp;
    double psi_pd = 0, psi_ns = 0;
    bool complex_pair_near_unit = false;
    std::vector<long long> pieces;
  };
  bool probe(const Vec& u, Probe& pr) const {
    State g;
    Eigen::Matrix<double, d, d + 1> dg;
    jacobian_t<M> mono;
    if (!residual(u, g, dg, &mono)) return false;
    pr.bp.parameter = u(d);
    pr.bp.x = head(u);
    pr.bp.multipliers = sorted_eigenvalues(mono);
    pr.bp.stability = classify(pr.bp.multipliers, o.unit_circle_tol);
    pr.psi_pd = (mono + jacobian_t<M>::Identity()).determinant();
    double ns = 1.0;
    bool cplx = false;
    const auto& mu = pr.bp.multipliers;
    for (int i = 0; i < mu.size(); ++i)
      for (int j = i + 1; j < mu.size(); ++j) {
        ns *= (mu(i) * mu(j) - 1.0).real();
        if (std::abs(mu(i).imag()) > 1e-12 && std::abs(std::conj(mu(i)) - mu(j)) < 1e-9) cplx = true;
      }
    pr.psi_ns = d >= 2 ? ns : 1.0;
    pr.complex_pair_near_unit = cplx;
    pr.pieces = pieces(u);
    return true;
  }

  /// Smooth-piece labels of the orbit points (empty for smooth maps).
  std::vector<long long> pieces(const Vec& u) const {
    std::vector<long long> out;
    if constexpr (has_pieces<M>) {
      const M m = family(u(d));
      State x = head(u);
      for (int i = 0; i < p; ++i) {
        out.push_back(m.piece(x));
        x = m(x);
      }
    }
    return out;
  }
};

}  // namespace detail

/// Continues the period-p orbit through (x0, μ0) of the family `family` for μ in
/// [mu_from, mu_to] by pseudo-arclength continuation, locating events, switching onto
/// period-2p branches at flips up to `max_period`. The branch so far is kept on failure
/// (status and message of the branch say where and why it stopped).
template <map_family F>
ContinuationResult continue_orbit(const F& family, const state_t<std::decay_t<decltype(std::declval<const F&>()(0.0))>>& x0,
                                  double mu0, double mu_from, double mu_to, const ContinuationOptions& opt = {});

}  // namespace tapdyn::analysis

#include "tapdyn/analysis/continuation_impl.hpp"
