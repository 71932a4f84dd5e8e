// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <limits>
#include <numbers>
#include <vector>
#include <cmath>

#include "tapdyn/core/system.hpp"

namespace tapdyn::maps {

/// Ikeda map (laser ring cavity), in the real form
///   x' = a + u (x cos t − y sin t),  y' = u (x sin t + y cos t),  t = κ − η / (1 + x² + y²).
/// det J = u², so λ1 + λ2 = 2 ln u. Defaults: the chaotic attractor at u = 0.9.
/// K. Ikeda, Opt. Commun. 30, 257 (1979); S. M. Hammel, C. K. R. T. Jones, J. V. Moloney,
/// J. Opt. Soc. Am. B 2, 552 (1985).
struct IkedaMap {
  using State = Eigen::Vector2d;  ///< (x, y) = (Re z, Im z) of the cavity field
  double u = 0.9;      ///< dissipation u (per-round-trip field gain), in (0, 1]
  double a = 1.0;      ///< input field amplitude a
  double kappa = 0.4;  ///< cavity phase offset κ (rad)
  double eta = 6.0;    ///< nonlinear phase strength η (rad)

  State operator()(const State& x) const {
    const double t = kappa - eta / (1.0 + x.squaredNorm());
    const double c = std::cos(t), s = std::sin(t);
    return State(a + u * (x(0) * c - x(1) * s), u * (x(0) * s + x(1) * c));
  }
  Eigen::Matrix2d jacobian(const State& x) const {
    const double q = 1.0 + x.squaredNorm();
    const double t = kappa - eta / q;
    const double c = std::cos(t), s = std::sin(t);
    // dt/dx = 2ηx/q², dt/dy = 2ηy/q².
    const double tx = 2.0 * eta * x(0) / (q * q), ty = 2.0 * eta * x(1) / (q * q);
    const double rx = -(x(0) * s + x(1) * c);  // d/dt of (x cos t − y sin t)
    const double ry = x(0) * c - x(1) * s;     // d/dt of (x sin t + y cos t)
    Eigen::Matrix2d j;
    j << u * (c + rx * tx), u * (-s + rx * ty), u * (s + ry * tx), u * (c + ry * ty);
    return j;
  }

  /// Catalogue entry (tapdyn::SystemInfo); the map is registered by its place in maps::AnyMap.
  static SystemInfo describe() {
    return {.name = "ikeda",
            .description = "Ikeda map z' = a + u z exp(i (kappa - eta / (1 + |z|^2))), z = x + i y",
            .source = "K. Ikeda, Opt. Commun. 30, 257 (1979)", .variables = {"x", "y"},
            .parameters = parameter_infos<IkedaMap>(), .default_ic = {0.1, 0.1}, .ic_low = {-1.0, -1.0},
            .ic_high = {1.0, 1.0}, .constant_det = true};
  }
  /// v(spec, field) for each parameter, in catalogue order.
  template <class Self, class V>
  static void visit_parameters(Self& m, V&& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    v(ParameterSpec{"u", 0, 1, true, false, "1", "dissipation, det J = u^2"}, m.u);
    v(ParameterSpec{"a", -inf, inf, false, false, "1", "input field amplitude"}, m.a);
    v(ParameterSpec{"kappa", -inf, inf, false, false, "rad", "cavity phase offset"}, m.kappa);
    v(ParameterSpec{"eta", -inf, inf, false, false, "rad", "nonlinear phase strength"}, m.eta);
  }
};

}  // namespace tapdyn::maps
