// SPDX-License-Identifier: MIT
#pragma once
/// A map defined at run time (a tapdyn::RuntimeSystem, e.g. a user equation file read by
/// lib/usersys) as a catalogue map with a fixed-size state: x ↦ reduce(f(x)), circle
/// variables reduced to [offset, offset + period) as tapdyn::wrap does for the built-in maps.
/// Held in maps::AnyMap for D = 1..3; built by make_map from a run-time registry entry.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/wrap.hpp"

namespace tapdyn::maps {

template <int D>
class RuntimeMap {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  RuntimeMap() = default;
  /// `info` is a registry entry (stable for the life of the process); parameters at its defaults.
  RuntimeMap(std::shared_ptr<const RuntimeSystem> sys, const SystemInfo* info)
      : sys_(std::move(sys)), info_(info), kernel_(sys_->f_kernel()), jkernel_(sys_->jacobian_kernel()),
        dynamic_domains_(sys_->domains_depend_on_parameters()) {
    for (const auto& p : info_->parameters) p_.push_back(p.default_value);
    sys_->domains(p_.data(), periods_.data(), offsets_.data());
  }
  State operator()(const State& x) const {
    State y;
    if (kernel_ != nullptr) kernel_(x.data(), p_.data(), 0.0, y.data());
    else sys_->f(x.data(), p_.data(), 0.0, y.data());
    State per = periods_, off = offsets_;
    if (dynamic_domains_) sys_->domains(p_.data(), per.data(), off.data());
    for (int i = 0; i < D; ++i)
      if (per(i) > 0.0) y(i) = wrap(y(i) - off(i), per(i)) + off(i);
    return y;
  }
  Eigen::Matrix<double, D, D> jacobian(const State& x) const {
    Eigen::Matrix<double, D, D, (D == 1 ? Eigen::ColMajor : Eigen::RowMajor)> j;  // row-major, as the kernel writes
    if (jkernel_ != nullptr) jkernel_(x.data(), p_.data(), 0.0, j.data());
    else sys_->jacobian(x.data(), p_.data(), 0.0, j.data());
    return j;
  }
  /// Circle periods at the current parameters (0: not a circle).
  State periods() const {
    if (!dynamic_domains_) return periods_;
    State per, off;
    sys_->domains(p_.data(), per.data(), off.data());
    return per;
  }
  long long piece(const State& x) const { return sys_->piece(x.data(), p_.data(), 0.0); }
  const SystemInfo& info() const { return *info_; }

  /// v(spec, field) for each parameter, in the file's order (as the built-in maps' visitors).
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
  bool dynamic_domains_ = false;
  State periods_ = State::Zero(), offsets_ = State::Zero();
};

}  // namespace tapdyn::maps
