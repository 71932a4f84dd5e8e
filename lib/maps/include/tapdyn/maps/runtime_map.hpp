// SPDX-License-Identifier: MIT
#pragma once
/// A map defined at run time (a tapdyn::RuntimeSystem, e.g. a user equation file read by
/// lib/usersys) as a catalogue map with a fixed-size state: x ↦ reduce(f(x)), circle
/// variables reduced to [offset, offset + period) as tapdyn::wrap does for the built-in maps.
/// Held in maps::AnyMap for D = 1..3; built by make_map from a run-time registry entry.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tapdyn/core/runtime_binding.hpp"
#include "tapdyn/core/wrap.hpp"

namespace tapdyn::maps {

template <int D>
class RuntimeMap : public RuntimeBinding {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  RuntimeMap() = default;
  /// `info` is a registry entry (stable for the life of the process); parameters at its defaults.
  RuntimeMap(std::shared_ptr<const RuntimeSystem> sys, const SystemInfo* info)
      : RuntimeBinding(std::move(sys), info), dynamic_domains_(sys_->domains_depend_on_parameters()) {
    sys_->domains(p_.data(), periods_.data(), offsets_.data());
  }
  State operator()(const State& x) const {
    State y;
    f(x.data(), 0.0, y.data());
    State per = periods_, off = offsets_;
    if (dynamic_domains_) sys_->domains(p_.data(), per.data(), off.data());
    for (int i = 0; i < D; ++i)
      if (per(i) > 0.0) y(i) = wrap(y(i) - off(i), per(i)) + off(i);
    return y;
  }
  Eigen::Matrix<double, D, D> jacobian(const State& x) const {
    Eigen::Matrix<double, D, D, (D == 1 ? Eigen::ColMajor : Eigen::RowMajor)> j;  // row-major, as the kernel writes
    jacobian_row_major(x.data(), 0.0, j.data());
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

 private:
  bool dynamic_domains_ = false;
  State periods_ = State::Zero(), offsets_ = State::Zero();
};

}  // namespace tapdyn::maps
