// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>
#include <cmath>

#include "tapdyn/core/wrap.hpp"

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Physical parameters of a periodically tapped column, from which ComMap's
/// dimensionless (ρ, γ, P) follow. SI units.
struct TapPhysical {
  double e = 0.9;                        ///< restitution coefficient e = ρ, in (0, 1]
  double a = 0.0015;                     ///< tap amplitude a (m); paper: 0.75 d, d = 0.2 cm
  double omega = std::numbers::pi / 0.05;  ///< tap angular frequency ω (rad/s): a half sine of duration τ = π/ω = 0.05 s
  double tap_period = 0.1;               ///< tap period T (s); paper: taps at f = 10 Hz
  double n_particles = 20;               ///< particles in the column N (the paper's Fig. 5 case)
  double g = 9.81;                       ///< gravitational acceleration g (m/s²)
};

/// γ = 2ω²a(1 + e)/g* with g* = g/N: the forcing parameter of ComMap for a physical tap.
constexpr double com_gamma(const TapPhysical& p) {
  return 2.0 * p.omega * p.omega * p.a * (1.0 + p.e) / (p.g / p.n_particles);
}

/// Centre-of-mass map of a periodically tapped column of N particles:
///   θ' = (θ + v) mod P,   v' = ρ v + γ W(θ'),
/// with W(s) = cos s on [0, π] and 0 on (π, P) (the half-sine tap's velocity profile in
/// the reduced phase), P = ωT and γ = 2ω²a(1 + ρ)/g*, g* = g/N.
/// det J = ρ everywhere off the switching lines θ' = 0, π (W jumps there).
/// D. Blackmore, A. Rosato, X. Tricoche, K. Urban, L. Zou, "Analysis, simulation and
/// visualization of 1D tapping via reduced dynamical models", Physica D 273–274, 14–27 (2014).
/// See also: HolmesMap, from_physical.
struct ComMap {
  using State = Eigen::Vector2d;  ///< (θ phase in [0, P), v velocity in phase units)
  double rho = 0.9;                 ///< restitution ρ = e, in (0, 1]
  double gamma = com_gamma(TapPhysical{});  ///< forcing γ = 2ω²a(1+ρ)/g* (dimensionless); default ≈ 45.88: the paper's Fig. 5 taps (TapPhysical{})
  double period = 2 * std::numbers::pi;  ///< P = ωT, tap period in phase units; default 2π (taps at 10 Hz of duration 0.05 s)

  /// Tap velocity profile W(s) for s in [0, P).
  double w(double s) const { return s <= std::numbers::pi ? std::cos(s) : 0.0; }
  double dw(double s) const { return s <= std::numbers::pi ? -std::sin(s) : 0.0; }

  State operator()(const State& x) const {
    const double th = wrap(x(0) + x(1), period);
    return State(th, rho * x(1) + gamma * w(th));
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    const double th = wrap(x(0) + x(1), period);
    const double gw = gamma * dw(th);
    Eigen::Matrix2d j;
    j << 1.0, 1.0, gw, rho + gw;
    return j;
  }
  State periods() const { return State(period, 0.0); }
  /// Label of the smooth piece used by the step from x: which lap of the circle θ + v lands
  /// on and whether it lands in the tap window [0, π] or after it. W jumps where the label
  /// changes (θ + v ≡ 0 or π mod P): a border-collision boundary for continuation.
  long long piece(const State& x) const {
    const double s = x(0) + x(1);
    const auto lap = static_cast<long long>(std::floor(s / period));
    return 2 * lap + (wrap(s, period) > std::numbers::pi ? 1 : 0);
  }

  /// (ρ, γ, P) of a tapped column: ρ = e, P = ωT, γ = 2ω²a(1+e)/(g/N).
  static ComMap from_physical(const TapPhysical& p) {
    ComMap m;
    m.rho = p.e;
    m.period = p.omega * p.tap_period;
    m.gamma = com_gamma(p);
    return m;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "com-map",
            .description = "centre of mass of a periodically tapped column: th' = (th + v) mod P, v' = rho v + gamma W(th'), "
                           "W(s) = cos s on [0, pi], 0 on (pi, P)",
            .source = "Blackmore, Rosato, Tricoche, Urban, Zou, Physica D 273-274, 14 (2014)",
            .variables = {"theta", "v"}, .parameters = parameter_infos<ComMap>(), .physical = physical_infos(),
            .default_ic = {1.0, 0.5}, .ic_low = {0.0, 0.0}, .ic_high = {2 * std::numbers::pi, 10.0},
            .constant_det = true, .plot_variable = 1};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"rho", 0, 1, true, false, "1", "restitution rho = e"}, m.rho);
    v(ParameterSpec{"gamma", 0, inf, false, false, "1", "forcing gamma = 2 omega^2 a (1 + rho) / g*, g* = g/N"}, m.gamma);
    v(ParameterSpec{"P", 0, inf, true, false, "rad", "tap period in phase units, P = omega T"}, m.period);
  }
  /// The physical parameters (from_physical converts them), in catalogue order.
  using Physical = TapPhysical;
  template <class V>
  static void visit_physical(Physical& p, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"e", 0, 1, true, false, "1", "restitution coefficient (sets rho)"}, p.e);
    v(ParameterSpec{"a", 0, inf, false, false, "m", "tap amplitude"}, p.a);
    v(ParameterSpec{"omega", 0, inf, true, false, "rad/s", "tap angular frequency (half sine lasts pi/omega)"}, p.omega);
    v(ParameterSpec{"T", 0, inf, true, false, "s", "tap period (1/f)"}, p.tap_period);
    v(ParameterSpec{"N", 1, inf, false, false, "1", "number of particles in the column"}, p.n_particles);
    v(ParameterSpec{"g", 0, inf, true, false, "m/s^2", "gravitational acceleration"}, p.g);
  }
  static std::vector<ParameterInfo> physical_infos() {
    Physical p{};
    std::vector<ParameterInfo> out;
    visit_physical(p, [&](const ParameterSpec& s, double& f) {
      out.push_back(ParameterInfo{s.name, f, s.min, s.max, s.min_open, s.max_open, s.units, s.help});
    });
    return out;
  }
};

}  // namespace tapdyn::maps
