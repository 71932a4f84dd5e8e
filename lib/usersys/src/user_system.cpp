// SPDX-License-Identifier: MIT
#include "tapdyn/usersys/user_system.hpp"

#include "tapdyn/core/number.hpp"
#include "tapdyn/core/units.hpp"

namespace tapdyn::usersys {

UserSystemBase::UserSystemBase(std::shared_ptr<const Model> model) : model_(std::move(model)) {
  p_ = default_parameters(model_->spec());
  refresh();
}

void UserSystemBase::refresh() {
  const std::size_t n = static_cast<std::size_t>(model_->dimension());
  periods_.assign(n, 0.0);
  offsets_.assign(n, 0.0);
  model_->domains(p_.data(), periods_.data(), offsets_.data());
  any_circle_ = false;
  for (double per : periods_) any_circle_ = any_circle_ || per > 0.0;
  forcing_period_ = model_->forcing_period(p_.data());
}

int UserSystemBase::parameter_index(std::string_view name) const {
  const auto& ps = model_->spec().parameters;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps[i].name == name) return static_cast<int>(i);
  return -1;
}

double UserSystemBase::get(std::string_view name) const {
  const int i = parameter_index(name);
  if (i < 0) throw InvalidArgument(spec().name + " has no parameter '" + std::string(name) + "'");
  return p_[static_cast<std::size_t>(i)];
}

void UserSystemBase::set(std::string_view name, double value) {
  const Assignment a{std::string(name), value};
  set(std::span<const Assignment>(&a, 1));
}

void UserSystemBase::set(std::span<const Assignment> sets) {
  std::vector<double> p = p_;
  for (const auto& s : sets) {
    const int i = parameter_index(s.name);
    if (i < 0) {
      std::string known;
      for (const auto& q : spec().parameters) known += (known.empty() ? "" : ", ") + q.name;
      throw InvalidArgument("unknown parameter '" + s.name + "' of " + spec().name + "; known: " +
                            (known.empty() ? "(none)" : known));
    }
    const auto& q = spec().parameters[static_cast<std::size_t>(i)];
    p[static_cast<std::size_t>(i)] = convert_unit(s.value, s.unit, q.units, spec().name + " parameter " + q.name);
  }
  check_parameters(spec(), p);
  p_ = std::move(p);
  refresh();
}

DynamicUserMap::DynamicUserMap(std::shared_ptr<const Model> m) : UserSystemBase(std::move(m)) {
  if (spec().kind != SystemKind::map) throw InvalidArgument(spec().file + " is a flow, not a map");
}
DynamicUserMap::State DynamicUserMap::operator()(const State& x) const {
  if (x.size() != dimension()) throw InvalidArgument(spec().name + ": state of size " + std::to_string(x.size()));
  State y(dimension());
  model_->f(x.data(), p_.data(), 0.0, y.data());
  reduce(y.data());
  return y;
}
Eigen::MatrixXd DynamicUserMap::jacobian(const State& x) const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(dimension(), dimension());
  model_->jacobian(x.data(), p_.data(), 0.0, j.data());
  return j;
}
Eigen::MatrixXd DynamicUserMap::parameter_jacobian(const State& x) const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(dimension(), static_cast<Eigen::Index>(p_.size()));
  model_->parameter_jacobian(x.data(), p_.data(), 0.0, j.data());
  return j;
}
DynamicUserMap::State DynamicUserMap::periods() const {
  return Eigen::Map<const Eigen::VectorXd>(periods_.data(), static_cast<Eigen::Index>(periods_.size()));
}

DynamicUserFlow::DynamicUserFlow(std::shared_ptr<const Model> m) : UserSystemBase(std::move(m)) {
  if (spec().kind != SystemKind::flow) throw InvalidArgument(spec().file + " is a map, not a flow");
}
void DynamicUserFlow::operator()(const State& x, State& dxdt, double t) const {
  dxdt.resize(dimension());
  model_->f(x.data(), p_.data(), t, dxdt.data());
}
void DynamicUserFlow::jacobian(const State& x, Eigen::MatrixXd& j, double t) const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r(dimension(), dimension());
  model_->jacobian(x.data(), p_.data(), t, r.data());
  j = r;
}

}  // namespace tapdyn::usersys
