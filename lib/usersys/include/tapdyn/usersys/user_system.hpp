// SPDX-License-Identifier: MIT
#pragma once
/// User maps and flows as system values: a shared immutable Model plus the parameter values.
/// Copying one copies the parameters (a sweep is "copy, change a parameter, run").
///
/// lib/core's concepts (iterated_map, has_jacobian, ...) and lib/flows' vector_field require a
/// fixed-size Eigen state (RowsAtCompileTime > 0), so the analyses take `UserMap<D>` /
/// `UserFlow<D>` with D the state dimension known where the analysis is instantiated;
/// `DynamicUserMap` / `DynamicUserFlow` (Eigen::VectorXd state) are for callers that only
/// evaluate. `with_dimension<D>` dispatches a run-time dimension to D = 1..max_fixed_dimension.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/usersys/model.hpp"

namespace tapdyn::usersys {

/// Largest state dimension with a fixed-size system type (UserMap<D>, UserFlow<D>).
inline constexpr int max_fixed_dimension = 8;

/// Parameters and circle domains shared by the user system types.
class UserSystemBase {
 public:
  UserSystemBase() = default;
  /// The model at its default parameters.
  explicit UserSystemBase(std::shared_ptr<const Model> model);
  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& model_ptr() const { return model_; }
  const SystemSpec& spec() const { return model_->spec(); }
  int dimension() const { return model_->dimension(); }
  std::span<const double> parameters() const { return p_; }
  /// Sets parameter `name` (checked against its interval and the divisions): InvalidArgument.
  void set(std::string_view name, double value);
  /// Sets several parameters, then checks them together.
  void set(std::span<const Assignment> sets);
  /// Value of parameter `name` (InvalidArgument if there is none).
  double get(std::string_view name) const;
  /// Index of parameter `name`, or -1.
  int parameter_index(std::string_view name) const;
  /// Forcing period at the current parameters (NaN if autonomous).
  double period() const { return forcing_period_; }

 protected:
  void refresh();
  std::shared_ptr<const Model> model_;
  std::vector<double> p_;
  std::vector<double> periods_, offsets_;
  bool any_circle_ = false;
  double forcing_period_ = 0.0;
  /// Reduces circle variables to [offset, offset + period), as the built-in maps do.
  void reduce(double* x) const {
    if (!any_circle_) return;
    for (std::size_t i = 0; i < periods_.size(); ++i) {
      const double per = periods_[i];
      if (per > 0.0) {
        const double off = offsets_[i];
        double r = std::fmod(x[i] - off, per);  // tapdyn::wrap
        if (r < 0.0) r += per;
        if (r >= per) r = 0.0;
        x[i] = r + off;
      }
    }
  }
};

/// A user map with a D-dimensional fixed-size state: x ↦ reduce(f(x)).
template <int D>
class UserMap : public UserSystemBase {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  using Jacobian = Eigen::Matrix<double, D, D>;
  UserMap() = default;
  explicit UserMap(std::shared_ptr<const Model> m) : UserSystemBase(std::move(m)) { check(); }
  State operator()(const State& x) const {
    State y;
    model_->f(x.data(), p_.data(), 0.0, y.data());
    reduce(y.data());
    return y;
  }
  /// Exact ∂f/∂x (the circle reduction has derivative 1).
  Jacobian jacobian(const State& x) const {
    Eigen::Matrix<double, D, D, Eigen::RowMajor> j;
    model_->jacobian(x.data(), p_.data(), 0.0, j.data());
    return j;
  }
  /// Exact ∂f/∂p, D × parameter count.
  Eigen::MatrixXd parameter_jacobian(const State& x) const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(D, p_.size());
    model_->parameter_jacobian(x.data(), p_.data(), 0.0, j.data());
    return j;
  }
  State periods() const {
    State s;
    for (int i = 0; i < D; ++i) s(i) = periods_[static_cast<std::size_t>(i)];
    return s;
  }
  long long piece(const State& x) const { return model_->piece(x.data(), p_.data(), 0.0); }

 private:
  void check() const {
    if (spec().kind != SystemKind::map) throw InvalidArgument(spec().file + " is a flow, not a map");
    if (dimension() != D)
      throw InvalidArgument(spec().file + ": dimension " + std::to_string(dimension()) + ", not " + std::to_string(D));
  }
};

/// A user flow with a D-dimensional fixed-size state, in odeint's System form.
template <int D>
class UserFlow : public UserSystemBase {
 public:
  using State = Eigen::Matrix<double, D, 1>;
  using Jacobian = Eigen::Matrix<double, D, D>;
  UserFlow() = default;
  explicit UserFlow(std::shared_ptr<const Model> m) : UserSystemBase(std::move(m)) { check(); }
  void operator()(const State& x, State& dxdt, double t) const { model_->f(x.data(), p_.data(), t, dxdt.data()); }
  void jacobian(const State& x, Jacobian& j, double t) const {
    Eigen::Matrix<double, D, D, Eigen::RowMajor> r;
    model_->jacobian(x.data(), p_.data(), t, r.data());
    j = r;
  }
  Eigen::MatrixXd parameter_jacobian(const State& x, double t) const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(D, p_.size());
    model_->parameter_jacobian(x.data(), p_.data(), t, j.data());
    return j;
  }

 private:
  void check() const {
    if (spec().kind != SystemKind::flow) throw InvalidArgument(spec().file + " is a map, not a flow");
    if (dimension() != D)
      throw InvalidArgument(spec().file + ": dimension " + std::to_string(dimension()) + ", not " + std::to_string(D));
  }
};

/// A user map with an Eigen::VectorXd state (any dimension; for evaluation, not the analyses).
class DynamicUserMap : public UserSystemBase {
 public:
  using State = Eigen::VectorXd;
  DynamicUserMap() = default;
  explicit DynamicUserMap(std::shared_ptr<const Model> m);
  State operator()(const State& x) const;
  Eigen::MatrixXd jacobian(const State& x) const;
  Eigen::MatrixXd parameter_jacobian(const State& x) const;
  State periods() const;
};

/// A user flow with an Eigen::VectorXd state.
class DynamicUserFlow : public UserSystemBase {
 public:
  using State = Eigen::VectorXd;
  DynamicUserFlow() = default;
  explicit DynamicUserFlow(std::shared_ptr<const Model> m);
  void operator()(const State& x, State& dxdt, double t) const;
  void jacobian(const State& x, Eigen::MatrixXd& j, double t) const;
};

/// Calls f(std::integral_constant<int, D>{}) for the run-time dimension d in 1..max_fixed_dimension;
/// throws InvalidArgument otherwise.
template <class F>
decltype(auto) with_dimension(int d, F&& f) {
  switch (d) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 7: return f(std::integral_constant<int, 7>{});
    case 8: return f(std::integral_constant<int, 8>{});
    default:
      throw InvalidArgument("user system of dimension " + std::to_string(d) + "; the analyses support 1 to " +
                            std::to_string(max_fixed_dimension));
  }
}

}  // namespace tapdyn::usersys
