// SPDX-License-Identifier: MIT
#pragma once
/// Non-symplectic references (classical RK4, adaptive Dormand–Prince) and odeint's
/// symplectic RKN McLachlan scheme as a cross-check for the separable magnets.
// odeint's Eigen adapter needs the whole of odeint declared first (Boost 1.74).
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <utility>

#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"

namespace tapdyn::hamiltonian {

/// Classical 4th-order Runge–Kutta (Kutta 1901; Hairer, Nørsett & Wanner, Solving ODEs I,
/// Table II.1.2). Not symplectic: energy errors grow secularly. It conserves linear
/// invariants (the linear impulse) to round-off, as every Runge–Kutta method does.
class RungeKutta4 : public StepperTypes {
 public:
  order_type order() const { return 4; }
  template <class System>
  void do_step(const System& sys, state_type& x, time_type t, time_type dt) {
    sys(x, k1_, t);
    y_ = x + (0.5 * dt) * k1_;
    sys(y_, k2_, t + 0.5 * dt);
    y_ = x + (0.5 * dt) * k2_;
    sys(y_, k3_, t + 0.5 * dt);
    y_ = x + dt * k3_;
    sys(y_, k4_, t + dt);
    x += (dt / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

 private:
  state_type k1_, k2_, k3_, k4_, y_;
};

/// Odeint's adaptive Dormand–Prince 5(4) (J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6,
/// 19 (1980)) behind the Stepper interface: each do_step integrates from t to t + dt with
/// error control to `abs_tolerance`, `rel_tolerance`. Not symplectic.
class DormandPrince5 : public StepperTypes {
 public:
  double abs_tolerance = 1e-10;  ///< absolute local error bound per internal step (state units)
  double rel_tolerance = 1e-10;  ///< relative local error bound per internal step
  order_type order() const { return 5; }
  template <class System>
  void do_step(const System& sys, state_type& x, time_type t, time_type dt) {
    namespace ode = boost::numeric::odeint;
    using Dopri = ode::runge_kutta_dopri5<state_type, double, state_type, double, ode::vector_space_algebra>;
    auto f = [&sys](const state_type& s, state_type& d, double tt) { sys(s, d, tt); };
    ode::integrate_adaptive(ode::make_controlled(abs_tolerance, rel_tolerance, Dopri{}), f, x, t, t + dt, dt);
  }
};

/// Odeint's symplectic_rkn_sb3a_mclachlan (order 4; R. I. McLachlan, SIAM J. Sci. Comput. 16,
/// 151 (1995)) for separable systems, on (positions, velocities): a cross-check of DriftKick.
class McLachlanRkn : public StepperTypes {
 public:
  order_type order() const { return 4; }
  template <separable_system System>
  void do_step(const System& sys, state_type& x, time_type t, time_type dt) {
    namespace ode = boost::numeric::odeint;
    using Rkn = ode::symplectic_rkn_sb3a_mclachlan<state_type, state_type, double, state_type, state_type, double,
                                                   ode::vector_space_algebra>;
    const Eigen::Index m = sys.n_positions();
    q_ = x.head(m);
    v_ = x.tail(m);
    auto drift = [](const state_type& v, state_type& dq) { dq = v; };
    auto kick = [&sys](const state_type& q, state_type& dv) {
      dv.resize(q.size());
      sys.acceleration(q, dv);
    };
    Rkn rkn;
    rkn.do_step(std::make_pair(drift, kick), std::make_pair(std::ref(q_), std::ref(v_)), t, dt);
    x.head(m) = q_;
    x.tail(m) = v_;
  }

 private:
  state_type q_, v_;
};

}  // namespace tapdyn::hamiltonian
