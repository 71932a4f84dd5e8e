// SPDX-License-Identifier: MIT
#pragma once
// Implementation of continue_orbit (included by continuation.hpp).
#include <Eigen/Eigenvalues>
#include <deque>
#include "tapdyn/core/progress.hpp"

namespace tapdyn::analysis {

namespace detail {

template <map_family F>
struct BranchRunner {
  using C = Continuer<F>;
  using Vec = typename C::Vec;
  using State = typename C::State;
  static constexpr int d = C::d;

  const F& family;
  const ContinuationOptions& o;
  double lo, hi;
  ContinuationResult& res;

  struct Switch {
    int period;
    Vec u;       // flip point (x*, μ*) of the parent branch
    State v;     // eigenvector of the multiplier −1
    int parent;
    double h0;
  };
  std::deque<Switch> queue;

  bool inside(double mu) const { return mu >= lo && mu <= hi; }

  int add_event(Branch& br, int branch_index, EventType type, const typename C::Probe& pr) {
    Event e;
    e.type = type;
    e.parameter = pr.bp.parameter;
    e.point = pr.bp.x;
    e.multipliers = pr.bp.multipliers;
    e.period = br.period;
    e.branch = branch_index;
    e.point_index = static_cast<int>(br.points.size());
    res.events.push_back(e);
    BranchPoint bp = pr.bp;
    bp.event = static_cast<int>(res.events.size()) - 1;
    br.points.push_back(bp);
    return bp.event;
  }

  /// Root of a test function along the step (u, t, s in [0, h]); NaN-safe.
  bool locate(const C& c, const Vec& u, const Vec& t, double h, const std::function<double(const Vec&)>& psi,
              typename C::Probe& out) {
    const std::function<double(double)> f = [&](double s) {
      Vec us;
      if (!c.point_at(u, t, s, us)) return std::nan("");
      return psi(us);
    };
    const double s = tapdyn::brent_root(f, 0.0, h, o.locate_tolerance, 0.0);
    if (!std::isfinite(s)) return false;
    Vec us;
    if (!c.point_at(u, t, s, us)) return false;
    return c.probe(us, out);
  }

  void run_branch(int period, Vec u, Vec t, double h, int parent) {
    C c{family, period, o};
    res.branches.push_back(Branch{period, parent, Status::not_run, {}, {}});
    const int bi = static_cast<int>(res.branches.size()) - 1;
    auto br = [&]() -> Branch& { return res.branches[static_cast<std::size_t>(bi)]; };
    typename C::Probe prev;
    if (!c.probe(u, prev)) {
      br().status = Status::non_finite;
      br().message = "cannot evaluate the orbit at the start of the branch";
      return;
    }
    br().points.push_back(prev.bp);
    bool flip_switched = false;
    Progress progress("branch points", o.max_points);
    while (static_cast<int>(br().points.size()) < o.max_points) {
      progress.update(static_cast<long long>(br().points.size()));
      Vec un, tn;
      typename C::Probe pr;
      const bool ok = c.point_at(u, t, h, un) && (un - u).norm() <= 2.0 * h && c.tangent(un, t, tn) && c.probe(un, pr);
      if (!ok && C::head(u + h * t).cwiseAbs().maxCoeff() > o.escape_radius) {
        br().status = Status::escaped;
        br().message = "the orbit leaves the escape radius near " + std::to_string(u(d));
        return;
      }
      if (!ok) {
        const double h_failed = h;
        h *= 0.5;
        if (h < o.min_step && c.pieces(u + h_failed * t) != prev.pieces) {
          // The corrector cannot cross a switching boundary when the orbit has no continuation
          // on the other piece; the step shrank onto it, so the last point is the border
          // collision to within min_step in arclength.
          br().points.pop_back();
          add_event(br(), bi, EventType::border_collision, prev);
          br().status = Status::ok;
          br().message = "border collision: an orbit point reaches a switching boundary of the map; the smooth branch ends";
          return;
        }
        if (h < o.min_step) {
          br().status = Status::not_converged;
          br().message = "step size fell below min_step at " + std::to_string(u(d)) +
                         " (corrector failed: singular or non-smooth branch)";
          return;
        }
        continue;
      }
      // Border collision: an orbit point changes smooth piece. Locate it by bisection on the
      // arclength (the label is discrete) and end the smooth branch there.
      if (pr.pieces != prev.pieces) {
        double a = 0.0, b = h;
        typename C::Probe pa = prev;
        while (b - a > o.locate_tolerance) {
          const double m = 0.5 * (a + b);
          Vec um;
          typename C::Probe pm;
          if (!c.point_at(u, t, m, um) || !c.probe(um, pm)) break;
          if (pm.pieces == prev.pieces) {
            a = m;
            pa = pm;
          } else {
            b = m;
          }
        }
        add_event(br(), bi, EventType::border_collision, pa);
        br().status = Status::ok;
        br().message = "border collision: an orbit point reaches a switching boundary of the map; the smooth branch ends";
        return;
      }
      struct Found {
        double s;
        EventType type;
        typename C::Probe probe;
      };
      std::vector<Found> found;
      if ((t(d) > 0) != (tn(d) > 0)) {
        typename C::Probe e;
        auto psi = [&](const Vec& us) {
          Vec ts;
          return c.tangent(us, t, ts) ? ts(d) : std::nan("");
        };
        if (locate(c, u, t, h, psi, e)) found.push_back({e.bp.parameter, EventType::fold, e});
      }
      if ((prev.psi_pd > 0) != (pr.psi_pd > 0)) {
        typename C::Probe e;
        auto psi = [&](const Vec& us) {
          typename C::Probe q;
          return c.probe(us, q) ? q.psi_pd : std::nan("");
        };
        if (locate(c, u, t, h, psi, e)) found.push_back({e.bp.parameter, EventType::flip, e});
      }
      // |ψ_NS| below 1e-9 at both ends: identically zero up to round-off (area-preserving maps,
      // det M = 1 everywhere), where its sign flickers without any bifurcation.
      const bool ns_genuine = std::max(std::abs(prev.psi_ns), std::abs(pr.psi_ns)) > 1e-9;
      if (ns_genuine && (prev.psi_ns > 0) != (pr.psi_ns > 0) &&
          (prev.complex_pair_near_unit || pr.complex_pair_near_unit)) {
        typename C::Probe e;
        auto psi = [&](const Vec& us) {
          typename C::Probe q;
          return c.probe(us, q) ? q.psi_ns : std::nan("");
        };
        // Only a complex pair on the unit circle is a Neimark–Sacker point (a real pair with
        // μ_iμ_j = 1 is a neutral saddle, no bifurcation).
        if (locate(c, u, t, h, psi, e) && e.complex_pair_near_unit) found.push_back({0, EventType::neimark_sacker, e});
      }
      // Events in order along the step.
      std::sort(found.begin(), found.end(), [&](const Found& x, const Found& y) {
        return (x.probe.bp.parameter - u(d)) * t(d) < (y.probe.bp.parameter - u(d)) * t(d);
      });
      // Leaving the interval: land exactly on its end (natural-parameter correction there).
      const bool leaving = !inside(un(d));
      Vec uend = un;
      typename C::Probe pend = pr;
      if (leaving) {
        const double bound = un(d) > hi ? hi : lo;
        Vec e_mu = Vec::Zero();
        e_mu(d) = 1.0;
        uend = u + (bound - u(d)) / (un(d) - u(d)) * (un - u);
        if (!c.correct(uend, e_mu, Vec::Zero(), bound) || !c.probe(uend, pend)) {
          uend = u;
          pend = prev;
        }
      }
      bool flip_located = false;
      for (const auto& f : found) {
        if (!inside(f.probe.bp.parameter)) continue;
        add_event(br(), bi, f.type, f.probe);
        flip_located = flip_located || f.type == EventType::flip;
        if (f.type == EventType::flip && o.max_period >= 2 * period && !flip_switched) {
          // Eigenvector of the multiplier −1 for the branch switch.
          State g;
          Eigen::Matrix<double, d, d + 1> dg;
          jacobian_t<typename C::M> mono;
          Vec uf = C::join(f.probe.bp.x, f.probe.bp.parameter);
          if (c.residual(uf, g, dg, &mono)) {
            Eigen::EigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(mono), true);
            int best = 0;
            for (int i = 1; i < d; ++i)
              if (std::abs(es.eigenvalues()(i) + 1.0) < std::abs(es.eigenvalues()(best) + 1.0)) best = i;
            State v = es.eigenvectors().col(best).real();
            v.normalize();
            const double prev_interval = res.cascade.empty() ? std::abs(f.probe.bp.parameter - u(d)) + o.step
                                                             : std::abs(f.probe.bp.parameter - res.cascade.back());
            queue.push_back({2 * period, uf, v, bi, prev_interval});
            flip_switched = true;
          }
        }
      }
      br().points.push_back(pend.bp);
      if (parent >= 0 && flip_located) {
        // A branch reached by switching serves the cascade: it ends at its own flip, where
        // the doubled branch takes over (its unstable continuation into the chaotic range
        // is not followed).
        br().status = Status::ok;
        br().message = "ended at its flip (cascade: the doubled branch continues)";
        return;
      }
      if (leaving) {
        br().status = Status::ok;
        br().message = "reached the end of the parameter interval";
        return;
      }
      u = un;
      t = tn;
      prev = pr;
      // Step growth after success; the cap scales with the state so that branches running off
      // to large |x| (e.g. a fixed point escaping as a parameter tends to 0) end in few steps.
      h = std::min(o.max_step * (1.0 + C::head(u).cwiseAbs().maxCoeff()), h * 1.3);
    }
    br().status = Status::not_converged;
    br().message = "stopped after max_points = " + std::to_string(o.max_points) + " points";
  }

  /// Switches onto the period-2p branch at a flip: Newton on {F^{2p}(x) = x, v·(x − x*) = ε}.
  void switch_branch(const Switch& s) {
    C c{family, s.period, o};
    const State xs = C::head(s.u);
    const double scale = 1.0 + xs.cwiseAbs().maxCoeff();
    Vec n = C::join(s.v, 0.0);
    for (double eps = 1e-3 * scale; eps >= 1e-8 * scale; eps *= 0.25) {
      Vec u = s.u;
      u.template head<d>() += eps * s.v;
      if (!c.correct(u, n, s.u, eps)) continue;
      // A genuine period-2p orbit: F^p(x) ≠ x, and close to the flip in the parameter.
      const auto m = family(u(d));
      State x = C::head(u);
      for (int i = 0; i < s.period / 2; ++i) x = m(x);
      if (wrapped_distance(x, C::head(u), periods_of(m)) < 0.1 * eps) continue;
      if (std::abs(u(d) - s.u(d)) > 0.1 * s.h0) continue;
      Vec t;
      if (!c.tangent(u, n, t)) continue;
      res.cascade.push_back(s.u(d));
      run_branch(s.period, u, t, std::min(o.step, std::max(10 * o.min_step, 0.02 * s.h0)), s.parent);
      return;
    }
    Branch b{s.period, s.parent, Status::not_converged,
             "branch switching at the flip at " + std::to_string(s.u(d)) + " found no period-" +
                 std::to_string(s.period) + " orbit",
             {}};
    res.branches.push_back(b);
  }
};

}  // namespace detail

template <map_family F>
ContinuationResult continue_orbit(const F& family, const state_t<std::decay_t<decltype(std::declval<const F&>()(0.0))>>& x0,
                                  double mu0, double mu_from, double mu_to, const ContinuationOptions& opt) {
  validate(opt);
  using R = detail::BranchRunner<F>;
  using C = typename R::C;
  ContinuationResult res;
  if (!(mu_from < mu_to) || !(mu0 >= mu_from && mu0 <= mu_to)) {
    throw InvalidArgument("continuation interval [" + std::to_string(mu_from) + ", " + std::to_string(mu_to) +
                          "] must satisfy FROM < TO and contain the start value " + std::to_string(mu0));
  }
  const auto start = periodic_orbit(family(mu0), x0, PeriodicOptions{.period = opt.period});
  if (start.status != Status::ok) {
    res.status = start.status;
    res.message = "no period-" + std::to_string(opt.period) + " orbit near the initial condition at " +
                  std::to_string(mu0) + ": " + start.message;
    return res;
  }
  if (start.period != opt.period) {
    res.status = Status::not_converged;
    res.message = "Newton converged to an orbit of minimal period " + std::to_string(start.period) +
                  ", not " + std::to_string(opt.period) + "; give --period " + std::to_string(start.period) +
                  " or another initial condition";
    return res;
  }
  R runner{family, opt, mu_from, mu_to, res, {}};
  C c{family, opt.period, opt};
  typename C::Vec u = C::join(start.points.front(), mu0), t_ref = C::Vec::Zero(), t;
  t_ref(C::d) = opt.direction;
  if (!c.tangent(u, t_ref, t)) {
    res.status = Status::non_finite;
    res.message = "no tangent at the start (singular: the start is a fold or branch point)";
    return res;
  }
  runner.run_branch(opt.period, u, t, opt.step, -1);
  while (!runner.queue.empty()) {
    const auto s = runner.queue.front();
    runner.queue.pop_front();
    runner.switch_branch(s);
  }
  // Cascade: flip values of the chain p → 2p → 4p … (the first switch of each period).
  if (!res.cascade.empty()) {
    // The last branch's own flip (if located) closes the list.
    for (const auto& e : res.events)
      if (e.type == EventType::flip && e.period == res.branches.back().period && e.parameter != res.cascade.back())
        { res.cascade.push_back(e.parameter); break; }
  }
  for (std::size_t k = 1; k + 1 < res.cascade.size(); ++k) {
    res.feigenbaum.push_back((res.cascade[k] - res.cascade[k - 1]) / (res.cascade[k + 1] - res.cascade[k]));
  }
  res.status = Status::ok;
  for (const auto& b : res.branches) {
    // A branch that runs off to infinity ends naturally; other endings are failures.
    if (b.status != Status::ok && b.status != Status::escaped) {
      res.status = b.status;
      res.message = "period-" + std::to_string(b.period) + " branch: " + b.message;
      break;
    }
  }
  return res;
}

}  // namespace tapdyn::analysis
