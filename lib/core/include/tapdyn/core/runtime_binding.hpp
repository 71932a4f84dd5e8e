// SPDX-License-Identifier: MIT
#pragma once
/// What a catalogue type built on a RuntimeSystem holds, whatever its kind: the system, its
/// registry entry, the parameter values and the native kernels. maps::RuntimeMap and
/// flows::RuntimeFlow derive from it and add their kind's evaluation.
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn {

class RuntimeBinding {
 public:
  RuntimeBinding() = default;
  /// `info` is a registry entry (stable for the life of the process); parameters at its defaults.
  RuntimeBinding(std::shared_ptr<const RuntimeSystem> sys, const SystemInfo* info)
      : sys_(std::move(sys)), info_(info), kernel_(sys_->f_kernel()), jkernel_(sys_->jacobian_kernel()) {
    for (const auto& p : info_->parameters) p_.push_back(p.default_value);
  }
  const SystemInfo& info() const { return *info_; }

  /// v(spec, field) for each parameter, in the file's order (as the built-in systems' visitors).
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    using Binding = std::conditional_t<std::is_const_v<Self>, const RuntimeBinding, RuntimeBinding>;
    Binding& b = m;
    for (std::size_t i = 0; i < b.p_.size(); ++i) {
      const ParameterInfo& p = b.info_->parameters[i];
      v(ParameterSpec{p.name.c_str(), p.min, p.max, p.min_open, p.max_open, p.units.c_str(), p.help.c_str()}, b.p_[i]);
    }
  }

 protected:
  /// out = f(x, p, t): the native kernel if compiled, else the system's virtual function.
  void f(const double* x, double t, double* out) const {
    if (kernel_ != nullptr) kernel_(x, p_.data(), t, out);
    else sys_->f(x, p_.data(), t, out);
  }
  /// out = ∂f/∂x (x, p, t), row-major.
  void jacobian_row_major(const double* x, double t, double* out) const {
    if (jkernel_ != nullptr) jkernel_(x, p_.data(), t, out);
    else sys_->jacobian(x, p_.data(), t, out);
  }

  std::shared_ptr<const RuntimeSystem> sys_;
  const SystemInfo* info_ = nullptr;
  std::vector<double> p_;
  RuntimeSystem::Kernel kernel_ = nullptr, jkernel_ = nullptr;
};

}  // namespace tapdyn
