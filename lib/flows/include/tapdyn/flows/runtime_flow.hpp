// SPDX-License-Identifier: MIT
#pragma once
/// A flow defined at run time (a tapdyn::RuntimeSystem, e.g. a user equation file read by
/// lib/usersys) as a catalogue vector field with a fixed-size state, in odeint's system form
/// with an exact Jacobian. Held in flows::AnyFlow for D = 2..4; built by make_flow from a
/// run-time registry entry.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn::flows {

template <int D>
class RuntimeFlow {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  RuntimeFlow() = default;
  /// `info` is a registry entry (stable for the life of the process); parameters at its defaults.
  RuntimeFlow(std::shared_ptr<const RuntimeSystem> sys, const SystemInfo* info)
      : sys_(std::move(sys)), info_(info), kernel_(sys_->f_kernel()), jkernel_(sys_->jacobian_kernel()) {
    for (const auto& p : info_->parameters) p_.push_back(p.default_value);
  }
  void operator()(const State& x, State& dxdt, double t) const {
    if (kernel_ != nullptr) kernel_(x.data(), p_.data(), t, dxdt.data());
    else sys_->f(x.data(), p_.data(), t, dxdt.data());
  }
  void jacobian(const State& x, Eigen::Matrix<double, D, D>& j, double t) const {
    Eigen::Matrix<double, D, D, Eigen::RowMajor> r;  // the kernel writes row-major
    if (jkernel_ != nullptr) jkernel_(x.data(), p_.data(), t, r.data());
    else sys_->jacobian(x.data(), p_.data(), t, r.data());
    j = r;
  }
  /// Forcing period at the current parameters; NaN if the flow is autonomous.
  double period() const { return sys_->forcing_period(p_.data()); }
  const SystemInfo& info() const { return *info_; }

  /// v(spec, field) for each parameter, in the file's order (as the built-in flows' visitors).
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    for (std::size_t i = 0; i < m.p_.size(); ++i) {
      const ParameterInfo& p = m.info_->parameters[i];
      v(ParameterSpec{p.name.c_str(), p.min, p.max, p.min_open, p.max_open, p.units.c_str(), p.help.c_str()}, m.p_[i]);
    }
  }

 private:
  std::shared_ptr<const RuntimeSystem> sys_;
  const SystemInfo* info_ = nullptr;
  std::vector<double> p_;
  RuntimeSystem::Kernel kernel_ = nullptr, jkernel_ = nullptr;
};

}  // namespace tapdyn::flows
