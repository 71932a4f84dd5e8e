// SPDX-License-Identifier: MIT
#pragma once
/// A flow defined at run time (a tapdyn::RuntimeSystem, e.g. a user equation file read by
/// lib/usersys) as a catalogue vector field with a fixed-size state, in odeint's system form
/// with an exact Jacobian. Held in flows::AnyFlow for D = 2..4; built by make_flow from a
/// run-time registry entry.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tapdyn/core/runtime_binding.hpp"

namespace tapdyn::flows {

template <int D>
class RuntimeFlow : public RuntimeBinding {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  using RuntimeBinding::RuntimeBinding;
  RuntimeFlow() = default;
  void operator()(const State& x, State& dxdt, double t) const { f(x.data(), t, dxdt.data()); }
  void jacobian(const State& x, Eigen::Matrix<double, D, D>& j, double t) const {
    Eigen::Matrix<double, D, D, Eigen::RowMajor> r;  // the kernel writes row-major
    jacobian_row_major(x.data(), t, r.data());
    j = r;
  }
  /// Forcing period at the current parameters; NaN if the flow is autonomous.
  double period() const { return sys_->forcing_period(p_.data()); }
};

}  // namespace tapdyn::flows
