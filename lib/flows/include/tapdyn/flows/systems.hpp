// SPDX-License-Identifier: MIT
#pragma once
/// The flow catalogue: vector fields as small values with odeint's System signature
/// `void operator()(const State& x, State& dxdt, double t) const` and an analytic
/// `jacobian(x, J, t)` (checked against finite differences in tests/flows).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>

#include "tapdyn/core/system.hpp"

namespace tapdyn::flows {

/// Lorenz flow ẋ = σ(y − x), ẏ = x(ρ − z) − y, ż = xy − βz; div = −(σ + 1 + β).
/// At (10, 28, 8/3): λ = 0.9056, 0, −14.5723 (Sprott, Chaos and Time-Series Analysis, 2003).
/// E. N. Lorenz, J. Atmos. Sci. 20, 130 (1963).
struct Lorenz {
  using State = Eigen::Vector3d;  ///< (x, y, z)
  double sigma = 10.0;            ///< Prandtl number σ
  double rho = 28.0;              ///< reduced Rayleigh number ρ
  double beta = 8.0 / 3.0;        ///< geometric factor β
  void operator()(const State& s, State& d, double /*t*/) const {
    d(0) = sigma * (s(1) - s(0));
    d(1) = s(0) * (rho - s(2)) - s(1);
    d(2) = s(0) * s(1) - beta * s(2);
  }
  void jacobian(const State& s, Eigen::Matrix3d& j, double /*t*/) const {
    j << -sigma, sigma, 0.0, rho - s(2), -1.0, -s(0), s(1), s(0), -beta;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the flow is registered by its place in flows::AnyFlow.
  static SystemInfo describe() {
    return {.name = "lorenz", .kind = SystemKind::flow,
            .description = "Lorenz flow x' = sigma (y - x), y' = x (rho - z) - y, z' = x y - beta z",
            .source = "E. N. Lorenz, J. Atmos. Sci. 20, 130 (1963)", .variables = {"x", "y", "z"},
            .parameters = parameter_infos<Lorenz>(), .default_ic = {1.0, 1.0, 1.0},
            .divergence = "-(sigma + 1 + beta)"};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"sigma", 0, inf, true, false, "1", "Prandtl number"}, m.sigma);
    v(ParameterSpec{"rho", -inf, inf, false, false, "1", "reduced Rayleigh number"}, m.rho);
    v(ParameterSpec{"beta", 0, inf, true, false, "1", "geometric factor"}, m.beta);
  }
};

/// Rössler flow ẋ = −y − z, ẏ = x + a y, ż = b + z(x − c).
/// At (0.2, 0.2, 5.7): λ = 0.0714, 0, −5.3943 (Sprott 2003). O. E. Rössler, Phys. Lett. A 57, 397 (1976).
struct Rossler {
  using State = Eigen::Vector3d;  ///< (x, y, z)
  double a = 0.2;                 ///< a
  double b = 0.2;                 ///< b
  double c = 5.7;                 ///< c
  void operator()(const State& s, State& d, double /*t*/) const {
    d(0) = -s(1) - s(2);
    d(1) = s(0) + a * s(1);
    d(2) = b + s(2) * (s(0) - c);
  }
  void jacobian(const State& s, Eigen::Matrix3d& j, double /*t*/) const {
    j << 0.0, -1.0, -1.0, 1.0, a, 0.0, s(2), 0.0, s(0) - c;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the flow is registered by its place in flows::AnyFlow.
  static SystemInfo describe() {
    return {.name = "rossler", .kind = SystemKind::flow,
            .description = "Rossler flow x' = -y - z, y' = x + a y, z' = b + z (x - c)",
            .source = "O. E. Rossler, Phys. Lett. A 57, 397 (1976)", .variables = {"x", "y", "z"},
            .parameters = parameter_infos<Rossler>(), .default_ic = {1.0, 1.0, 0.0}};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"a", -inf, inf, false, false, "1", "a"}, m.a);
    v(ParameterSpec{"b", -inf, inf, false, false, "1", "b"}, m.b);
    v(ParameterSpec{"c", -inf, inf, false, false, "1", "c"}, m.c);
  }
};

/// Forced Duffing oscillator ẍ + δẋ + αx + βx³ = γ cos ωt on (x, v). Forcing period 2π/ω.
/// Defaults: Ueda's chaotic regime (δ = 0.3, α = −1, β = 1, γ = 0.5, ω = 1.2 is the
/// two-well case of Guckenheimer & Holmes, Nonlinear Oscillations, 1983, §2.2).
struct Duffing {
  using State = Eigen::Vector2d;  ///< (x, v)
  double delta = 0.3;             ///< damping δ
  double alpha = -1.0;            ///< linear stiffness α
  double beta = 1.0;              ///< cubic stiffness β
  double gamma = 0.5;             ///< forcing amplitude γ
  double omega = 1.2;             ///< forcing angular frequency ω
  double period() const { return 2.0 * std::numbers::pi / omega; }
  void operator()(const State& s, State& d, double t) const {
    d(0) = s(1);
    d(1) = -delta * s(1) - alpha * s(0) - beta * s(0) * s(0) * s(0) + gamma * std::cos(omega * t);
  }
  void jacobian(const State& s, Eigen::Matrix2d& j, double /*t*/) const {
    j << 0.0, 1.0, -alpha - 3.0 * beta * s(0) * s(0), -delta;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the flow is registered by its place in flows::AnyFlow.
  static SystemInfo describe() {
    return {.name = "duffing", .kind = SystemKind::flow,
            .description = "forced Duffing oscillator x' = v, v' = -delta v - alpha x - beta x^3 + gamma cos(omega t)",
            .source = "Guckenheimer & Holmes, Nonlinear Oscillations (1983), sec. 2.2",
            .variables = {"x", "v"}, .parameters = parameter_infos<Duffing>(), .default_ic = {1.0, 0.0},
            .forced = true, .divergence = "-delta"};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"delta", -inf, inf, false, false, "1", "damping"}, m.delta);
    v(ParameterSpec{"alpha", -inf, inf, false, false, "1", "linear stiffness"}, m.alpha);
    v(ParameterSpec{"beta", -inf, inf, false, false, "1", "cubic stiffness"}, m.beta);
    v(ParameterSpec{"gamma", -inf, inf, false, false, "1", "forcing amplitude"}, m.gamma);
    v(ParameterSpec{"omega", 0, inf, true, false, "rad/time", "forcing angular frequency (period 2 pi/omega)"}, m.omega);
  }
};

/// Driven damped pendulum θ̈ + q θ̇ + sin θ = f cos ωt on (θ, θ̇), θ unwrapped.
/// Defaults q = 0.5, f = 1.2, ω = 2/3: chaotic (G. L. Baker, J. P. Gollub, Chaotic Dynamics, CUP 1996).
struct Pendulum {
  using State = Eigen::Vector2d;  ///< (theta, omega_dot): angle (rad), angular velocity
  double q = 0.5;                 ///< damping q
  double f = 1.2;                 ///< forcing amplitude f
  double omega = 2.0 / 3.0;       ///< forcing angular frequency ω
  double period() const { return 2.0 * std::numbers::pi / omega; }
  void operator()(const State& s, State& d, double t) const {
    d(0) = s(1);
    d(1) = -q * s(1) - std::sin(s(0)) + f * std::cos(omega * t);
  }
  void jacobian(const State& s, Eigen::Matrix2d& j, double /*t*/) const {
    j << 0.0, 1.0, -std::cos(s(0)), -q;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the flow is registered by its place in flows::AnyFlow.
  static SystemInfo describe() {
    return {.name = "pendulum", .kind = SystemKind::flow,
            .description = "driven damped pendulum theta' = w, w' = -q w - sin theta + f cos(omega t) (theta unwrapped)",
            .source = "G. L. Baker, J. P. Gollub, Chaotic Dynamics (CUP 1996)", .variables = {"theta", "w"},
            .parameters = parameter_infos<Pendulum>(), .default_ic = {0.2, 0.0}, .forced = true,
            .divergence = "-q"};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"q", -inf, inf, false, false, "1", "damping"}, m.q);
    v(ParameterSpec{"f", -inf, inf, false, false, "1", "forcing amplitude"}, m.f);
    v(ParameterSpec{"omega", 0, inf, true, false, "rad/time", "forcing angular frequency (period 2 pi/omega)"}, m.omega);
  }
};

/// Hénon–Heiles flow on (x, y, px, py): H = (px² + py² + x² + y²)/2 + x²y − y³/3.
/// M. Hénon, C. Heiles, Astron. J. 69, 73 (1964). See also: energy.
struct HenonHeiles {
  using State = Eigen::Vector4d;  ///< (x, y, px, py)
  void operator()(const State& s, State& d, double /*t*/) const {
    d(0) = s(2);
    d(1) = s(3);
    d(2) = -s(0) - 2.0 * s(0) * s(1);
    d(3) = -s(1) - s(0) * s(0) + s(1) * s(1);
  }
  void jacobian(const State& s, Eigen::Matrix4d& j, double /*t*/) const {
    j << 0, 0, 1, 0, 0, 0, 0, 1, -1.0 - 2.0 * s(1), -2.0 * s(0), 0, 0, -2.0 * s(0), -1.0 + 2.0 * s(1), 0, 0;
  }
  /// Energy H(x) (conserved).
  static double energy(const State& s) {
    return 0.5 * (s(2) * s(2) + s(3) * s(3) + s(0) * s(0) + s(1) * s(1)) + s(0) * s(0) * s(1) -
           s(1) * s(1) * s(1) / 3.0;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the flow is registered by its place in flows::AnyFlow.
  static SystemInfo describe() {
    // E = 1/8: px = sqrt(2E - py^2 - y^2 + 2 y^3/3) at x = 0, y = 0.1, py = 0.
    return {.name = "henon-heiles", .kind = SystemKind::flow,
            .description = "Henon-Heiles Hamiltonian H = (px^2 + py^2 + x^2 + y^2)/2 + x^2 y - y^3/3 (energy conserved)",
            .source = "M. Henon, C. Heiles, Astron. J. 69, 73 (1964)", .variables = {"x", "y", "px", "py"},
            .default_ic = {0.0, 0.1, std::sqrt(0.25 - 0.01 + 2.0 * 0.001 / 3.0), 0.0},
            .divergence = "0"};
  }
  /// No parameters.
  template <class Self, class V>
  static void visit_parameters(Self&, V&&) {}
};

}  // namespace tapdyn::flows
