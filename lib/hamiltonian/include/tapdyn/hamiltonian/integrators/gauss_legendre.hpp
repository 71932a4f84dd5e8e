// SPDX-License-Identifier: MIT
#pragma once
/// Gauss–Legendre collocation (implicit Runge–Kutta) with s = 1, 2, 3 stages.
#include <array>
#include <cmath>
#include <limits>

#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"

namespace tapdyn::hamiltonian {

/// Butcher tableau of the s-stage Gauss–Legendre method (order 2s): nodes c_i are the
/// zeros of the shifted Legendre polynomial P_s(2c − 1). Hairer, Lubich & Wanner,
/// Geometric Numerical Integration (Springer 2006), Ch. II; Hairer & Wanner,
/// Solving ODEs II, Sec. IV.5 (s = 3).
template <int S>
struct GaussTableau;
template <>
struct GaussTableau<1> {
  static constexpr std::array<std::array<double, 1>, 1> a{{{0.5}}};
  static constexpr std::array<double, 1> b{1.0};
  static constexpr std::array<double, 1> c{0.5};
};
template <>
struct GaussTableau<2> {
  static constexpr double r3 = 0.28867513459481288225;  // √3/6
  static constexpr std::array<std::array<double, 2>, 2> a{{{0.25, 0.25 - r3}, {0.25 + r3, 0.25}}};
  static constexpr std::array<double, 2> b{0.5, 0.5};
  static constexpr std::array<double, 2> c{0.5 - r3, 0.5 + r3};
};
template <>
struct GaussTableau<3> {
  static constexpr double q = 0.38729833462074168852;    // √15/10
  static constexpr double q15 = 0.25819888974716112568;  // √15/15
  static constexpr double q24 = 0.16137430609197570355;  // √15/24
  static constexpr double q30 = 0.12909944487358056284;  // √15/30
  static constexpr std::array<std::array<double, 3>, 3> a{{{5.0 / 36, 2.0 / 9 - q15, 5.0 / 36 - q30},
                                                           {5.0 / 36 + q24, 2.0 / 9, 5.0 / 36 - q24},
                                                           {5.0 / 36 + q30, 2.0 / 9 + q15, 5.0 / 36}}};
  static constexpr std::array<double, 3> b{5.0 / 18, 4.0 / 9, 5.0 / 18};
  static constexpr std::array<double, 3> c{0.5 - q, 0.5, 0.5 + q};
};

/// s-stage Gauss–Legendre step for any vector field (odeint System signature): order 2s,
/// symplectic for every Hamiltonian (also non-separable ones, so point vortices), symmetric,
/// and it conserves every quadratic invariant exactly (the angular impulse Σγ|z|²).
/// The stage equations Z_i = h Σ_j a_ij f(x + Z_j) are solved by fixed-point iteration
/// until round-off: stop when the update ‖ΔZ‖∞ is 0 or stops decreasing (HLW Ch. VIII);
/// the increment is added with compensated (Kahan) summation (HLW Ch. VIII), whose
/// carry is kept while the caller passes back the state this stepper produced.
/// `converged()` is false after a step whose iteration failed to contract within
/// `max_iterations`; the state is then still updated and the caller should report it
/// (the integrate driver turns it into Status::not_converged, naming the step).
/// Cost: s·(iterations + 1) evaluations of f per step. gauss_legendre<1> is the implicit midpoint rule.
template <int S>
class GaussLegendre : public StepperTypes {
 public:
  int max_iterations = 100;  ///< fixed-point sweeps per step before giving up

  order_type order() const { return 2 * S; }
  bool converged() const { return converged_; }
  int iterations() const { return iterations_; }

  template <class System>
  void do_step(const System& sys, state_type& x, time_type t, time_type dt) {
    using T = GaussTableau<S>;
    const auto n = x.size();
    if (carry_.size() != n || last_.size() != n || x != last_) carry_ = state_type::Zero(n);
    sys(x, f_[0], t);
    for (int i = 0; i < S; ++i) z_[i] = (T::c[i] * dt) * f_[0];
    double prev = std::numeric_limits<double>::infinity();
    converged_ = false;
    // A contracting iteration reaches round-off in well under max_iterations; once it
    // stops decreasing, further sweeps only shuffle the last bits.
    const double floor = 8.0 * std::numeric_limits<double>::epsilon() * (1.0 + x.lpNorm<Eigen::Infinity>());
    for (iterations_ = 1; iterations_ <= max_iterations; ++iterations_) {
      for (int i = 0; i < S; ++i) {
        y_ = x + z_[i];
        sys(y_, f_[i], t + T::c[i] * dt);
      }
      double delta = 0.0;
      for (int i = 0; i < S; ++i) {
        znew_ = state_type::Zero(n);
        for (int j = 0; j < S; ++j) znew_ += (T::a[i][j] * dt) * f_[j];
        delta = std::max(delta, (znew_ - z_[i]).template lpNorm<Eigen::Infinity>());
        z_[i] = znew_;
      }
      if (!std::isfinite(delta)) break;
      if (delta == 0.0 || (delta >= prev && prev <= 1e3 * floor) || delta <= 0.5 * floor) {
        converged_ = true;
        break;
      }
      prev = delta;
    }
    for (int i = 0; i < S; ++i) {
      y_ = x + z_[i];
      sys(y_, f_[i], t + T::c[i] * dt);
    }
    inc_ = state_type::Zero(n);
    for (int i = 0; i < S; ++i) inc_ += (T::b[i] * dt) * f_[i];
    // Kahan: x ← x + inc with the lost low-order bits carried to the next step.
    inc_ += carry_;
    y_ = x + inc_;
    carry_ = (x - y_) + inc_;
    x = y_;
    last_ = x;
  }

 private:
  std::array<state_type, S> z_, f_;
  state_type y_, znew_, inc_, carry_, last_;
  bool converged_ = true;
  int iterations_ = 0;
};

using ImplicitMidpoint = GaussLegendre<1>;

}  // namespace tapdyn::hamiltonian
