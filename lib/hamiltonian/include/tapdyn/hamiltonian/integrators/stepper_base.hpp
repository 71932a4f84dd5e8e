// SPDX-License-Identifier: MIT
#pragma once
/// The typedefs every tapdyn Hamiltonian stepper shares, so that Boost.Odeint's
/// integrate_const and observers drive them unchanged (odeint's Stepper concept:
/// state_type, value_type, deriv_type, time_type, order_type, stepper_category,
/// order(), do_step(sys, x, t, dt)).
#include <Eigen/Core>
#include <concepts>
#include <boost/numeric/odeint/stepper/stepper_categories.hpp>

namespace tapdyn::hamiltonian {

struct StepperTypes {
  using state_type = Eigen::VectorXd;
  using value_type = double;
  using deriv_type = Eigen::VectorXd;
  using time_type = double;
  using order_type = unsigned short;
  using stepper_category = boost::numeric::odeint::stepper_tag;
};

/// Systems whose splitting into drift ẋ = y and kick ẏ = a(x) the separable schemes use.
template <class S>
concept separable_system = requires(const S& s, const Eigen::VectorXd& q, Eigen::VectorXd& a) {
  { s.n_positions() } -> std::convertible_to<int>;
  s.acceleration(q, a);
};

}  // namespace tapdyn::hamiltonian
