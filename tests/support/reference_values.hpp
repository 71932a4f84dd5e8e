// SPDX-License-Identifier: MIT
#pragma once
// Published and exact reference values used by the tests, with sources
// (see also ../shared/reference-values.md and data/reference/README.md).
#include <cmath>
#include <numbers>

namespace tapdyn::reference {

// J. C. Sprott, Chaos and Time-Series Analysis (OUP 2003), Appendix A ("Common chaotic
// systems"): Hénon map a = 1.4, b = 0.3. Digits as published (about 1e-5).
inline constexpr double henon_lambda1 = 0.41922;
inline constexpr double henon_lambda2 = -1.62319;
inline constexpr double henon_kaplan_yorke = 1.25827;

// Logistic map period doublings: r1 = 3, r2 = 1 + √6 exact (multiplier −1 of the fixed point
// and the 2-cycle); r3 = 3.5440903596 published.
inline const double logistic_r2 = 1.0 + std::sqrt(6.0);
inline constexpr double logistic_r3 = 3.5440903596;

// Greene, J. Math. Phys. 20, 1183 (1979): last golden KAM torus of the standard map.
inline constexpr double standard_k_c = 0.971635406;

/// Holmes map, n-th period-1 orbit (v = 2πn) is a sink for lower < γ < upper
/// (from the fixed point's trace and determinant; Holmes, J. Sound Vib. 84, 173 (1982)).
inline double holmes_sink_lower(double alpha, int n) { return 2 * std::numbers::pi * n * (1 - alpha); }
inline double holmes_sink_upper(double alpha, int n) {
  const double pi = std::numbers::pi;
  return std::sqrt(4 * (1 + alpha) * (1 + alpha) + 4 * pi * pi * n * n * (1 - alpha) * (1 - alpha));
}

}  // namespace tapdyn::reference
