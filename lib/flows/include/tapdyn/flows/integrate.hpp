// SPDX-License-Identifier: MIT
#pragma once
/// Concepts for flows and the step-by-step integrators used by the flow adapters:
/// Boost.Odeint's Dormand–Prince 5(4) with dense output, or controlled Fehlberg 7(8).
// odeint's Eigen adapter needs the whole of odeint declared first (Boost 1.74).
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include "tapdyn/core/concepts.hpp"
#include "tapdyn/core/jacobian.hpp"

namespace tapdyn::flows {

/// A vector field with odeint's System signature on a fixed-size Eigen state.
template <class F>
concept vector_field = requires(const F& f, const state_t<F>& x, state_t<F>& dxdt, double t) {
  requires(state_t<F>::ColsAtCompileTime == 1);
  requires(state_t<F>::RowsAtCompileTime > 0);
  f(x, dxdt, t);
};

/// A vector field with an analytic Jacobian `jacobian(x, J, t)` (J = ∂f/∂x).
template <class F>
concept has_flow_jacobian = requires(const F& f, const state_t<F>& x, jacobian_t<F>& j, double t) {
  f.jacobian(x, j, t);
};

/// A periodically forced vector field: `period()` is the forcing period.
template <class F>
concept periodically_forced = requires(const F& f) {
  { f.period() } -> std::convertible_to<double>;
};

/// Jacobian ∂f/∂x of a vector field at (x, t): analytic if given, else core's
/// central_difference_jacobian of x ↦ f(x, t) (error ≈ ε^(2/3) relative for smooth fields).
template <vector_field F>
jacobian_t<F> flow_jacobian(const F& f, const state_t<F>& x, double t) {
  if constexpr (has_flow_jacobian<F>) {
    jacobian_t<F> j;
    f.jacobian(x, j, t);
    return j;
  } else {
    return central_difference_jacobian<jacobian_t<F>>(
        [&f, t](const state_t<F>& y) {
          state_t<F> d;
          f(y, d, t);
          return d;
        },
        x);
  }
}

/// Integration method.
enum class Method {
  dopri5,  ///< Dormand–Prince 5(4), dense output (J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6, 19, 1980)
  rkf78,   ///< Runge–Kutta–Fehlberg 7(8), controlled (E. Fehlberg, NASA TR R-287, 1968)
};
std::string_view to_string(Method m);
/// "dopri5" or "rkf78"; throws InvalidArgument otherwise.
Method parse_method(std::string_view name);

/// Integrator settings shared by the flow adapters and analyses.
struct IntegratorOptions {
  Method method = Method::dopri5;  ///< stepper
  double atol = 1e-10;             ///< absolute local error bound per step (state units)
  double rtol = 1e-10;             ///< relative local error bound per step
  double initial_dt = 1e-3;        ///< first trial step (time units); adapted afterwards
  double max_dt = 0.0;             ///< upper bound on the step (time units; 0: unbounded)
};
void validate(const IntegratorOptions& o);
template <class V>
void visit_fields(IntegratorOptions& o, V&& v) {
  v("atol", o.atol, "absolute local error tolerance of the integrator");
  v("rtol", o.rtol, "relative local error tolerance of the integrator");
  v("initial_dt", o.initial_dt, "first trial step of the integrator");
  v("max_dt", o.max_dt, "upper bound on the integrator step (0: none)");
}

namespace detail {
namespace ode = boost::numeric::odeint;
// odeint works on Eigen::VectorXd here: copying odeint's steppers copies their
// uninitialised fixed-size Eigen workspaces, which GCC 12 flags (-Wmaybe-uninitialized);
// dynamic vectors are sized once (initially_resizer) and never reallocated afterwards.
using Vec = Eigen::VectorXd;
using Dopri = ode::runge_kutta_dopri5<Vec, double, Vec, double, ode::vector_space_algebra>;
using Rkf78 = ode::runge_kutta_fehlberg78<Vec, double, Vec, double, ode::vector_space_algebra>;

/// The field f as an odeint system on Eigen::VectorXd.
template <vector_field F>
auto dynamic_system(const F& f) {
  return [&f](const Vec& x, Vec& d, double t) {
    const state_t<F> xs = x;
    state_t<F> ds;
    f(xs, ds, t);
    d = ds;
  };
}

/// The field f with its time origin moved to t0: g(x, τ) = f(x, t0 + τ). A section search
/// integrates in the local time τ so that step ends, interpolation parameters and root
/// brackets have the resolution of τ (one return time), not of the absolute time t0 + τ:
/// otherwise the rounding of t, |ẋ|·ulp(t), grows into the section residual on long orbits
/// (2.4e-10 for Lorenz at t ≈ 8000, measured).
template <vector_field F>
struct Shifted {
  using State = state_t<F>;
  F f;
  double t0 = 0.0;
  void operator()(const State& x, State& d, double tau) const { f(x, d, t0 + tau); }
  void jacobian(const State& x, jacobian_t<F>& j, double tau) const
    requires has_flow_jacobian<F>
  {
    f.jacobian(x, j, t0 + tau);
  }
};

/// Step-by-step integration with a continuous extension on the last step:
/// `step()` advances one accepted step; `state_at(t)` for t in [t_old, t_new] is dopri5's
/// dense-output interpolant (order 4) or, for rkf78, one explicit RKF78 step of length
/// t − t_old from the step's start (order 7, and as accurate as the accepted step since
/// it is shorter).
template <vector_field F>
class Stepper {
 public:
  using State = state_t<F>;
  Stepper(const F& f, const State& x0, double t0, const IntegratorOptions& o)
      : f_(f), o_(o), x_(x0), x_old_(x0), t_(t0), t_old_(t0), dt_(o.initial_dt),
        dense_(ode::make_dense_output(o.atol, o.rtol, Dopri{})),
        controlled_(ode::make_controlled(o.atol, o.rtol, Rkf78{})) {
    if (o.max_dt > 0.0) dt_ = std::min(dt_, o.max_dt);
    if (o_.method == Method::dopri5) dense_.initialize(x_, t0, dt_);
  }
  /// Advances one accepted step. Returns false if no step was accepted in 500 tries or
  /// the state became non-finite.
  bool step() {
    auto sys = dynamic_system(f_);
    // A step bound below the resolution of t (e.g. --max-dt 1e-320) can never advance time:
    // refuse the step instead of trying it forever (issue 14).
    if (o_.max_dt > 0.0 && t_ + o_.max_dt == t_) return false;
    if (o_.method == Method::dopri5) {
      if (o_.max_dt > 0.0 && dense_.current_time_step() > o_.max_dt)
        dense_.initialize(dense_.current_state(), dense_.current_time(), o_.max_dt);
      const auto steps = dense_.do_step(sys);
      t_old_ = steps.first;
      t_ = steps.second;
      x_ = dense_.current_state();
      x_old_ = dense_.previous_state();
    } else {
      x_old_ = x_;
      t_old_ = t_;
      for (int tries = 0; tries < 500; ++tries) {
        if (o_.max_dt > 0.0) dt_ = std::min(dt_, o_.max_dt);
        double t = t_;
        if (controlled_.try_step(sys, x_, t, dt_) == ode::success) {
          t_ = t;
          break;
        }
      }
      if (t_ == t_old_) return false;
    }
    return x_.allFinite() && t_ > t_old_;
  }
  State state_at(double t) const {
    if (t >= t_) return x_;
    if (t <= t_old_) return x_old_;
    Vec y = x_old_;
    if (o_.method == Method::dopri5) {
      dense_.calc_state(t, y);
    } else {
      Rkf78 one;
      one.do_step(dynamic_system(f_), y, t_old_, t - t_old_);
    }
    return y;
  }
  double time() const { return t_; }
  double previous_time() const { return t_old_; }
  State state() const { return x_; }

 private:
  using Dense = ode::dense_output_runge_kutta<ode::controlled_runge_kutta<Dopri>>;
  using Controlled = ode::controlled_runge_kutta<Rkf78>;
  F f_;
  IntegratorOptions o_;
  Vec x_, x_old_;
  double t_, t_old_, dt_;
  mutable Dense dense_;
  Controlled controlled_;
};

/// How an integration over [t0, t1] ended.
enum class IntegrationStop {
  reached,     ///< at t1
  non_finite,  ///< the state became NaN or infinite
  escaped,     ///< the guard said the state left its allowed region
  stalled,     ///< the step no longer advances time (it underflowed) or 500 trial steps failed
};

/// Integrates the odeint system `sys` on VectorXd from (x, t0) to t1 with the controlled
/// stepper of `o.method`. This is odeint's integrate_adaptive loop for controlled steppers
/// (same steps, same numbers) with three checks after every accepted step, so that a
/// solution blowing up in finite time or a step that underflows ends the run instead of
/// spinning forever (issue 14): a non-finite state, `escaped(x)` (a guard, e.g. an escape
/// radius on the state part of x), and a step that no longer advances t.
template <class System, class Guard>
IntegrationStop integrate_dynamic(System&& sys, Vec& x, double t0, double t1, const IntegratorOptions& o, Guard&& escaped) {
  const auto run = [&](auto stepper) {
    double t = t0, dt = std::min(o.initial_dt, t1 - t0);
    while (ode::detail::less_with_sign(t, t1, dt)) {
      if (ode::detail::less_with_sign(t1, static_cast<double>(t + dt), dt)) dt = t1 - t;
      if (t + dt == t) return IntegrationStop::stalled;  // either direction: dt may be negative
      int failures = 0;
      while (stepper.try_step(sys, x, t, dt) == ode::fail) {
        if (++failures >= 500 || t + dt == t) return IntegrationStop::stalled;
      }
      if (!x.allFinite()) return IntegrationStop::non_finite;
      if (escaped(x)) return IntegrationStop::escaped;
    }
    return IntegrationStop::reached;
  };
  if (o.method == Method::dopri5) return run(ode::make_controlled(o.atol, o.rtol, Dopri{}));
  return run(ode::make_controlled(o.atol, o.rtol, Rkf78{}));
}

/// The same without a guard.
template <class System>
IntegrationStop integrate_dynamic(System&& sys, Vec& x, double t0, double t1, const IntegratorOptions& o) {
  return integrate_dynamic(std::forward<System>(sys), x, t0, t1, o, [](const Vec&) { return false; });
}

/// Integrates the field f from (x, t0) to t1 with the chosen method (adaptive); see
/// integrate_dynamic for how it may end early.
template <vector_field F>
IntegrationStop integrate_to(const F& f, state_t<F>& x, double t0, double t1, const IntegratorOptions& o) {
  Vec y = x;
  const IntegrationStop stop = integrate_dynamic(dynamic_system(f), y, t0, t1, o);
  x = y;
  return stop;
}

}  // namespace detail
}  // namespace tapdyn::flows
