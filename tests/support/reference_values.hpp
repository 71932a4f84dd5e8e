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

// Hénon map a = 1.4, b = 0.3, correlation dimension: D2 = 1.21 ± 0.01 (P. Grassberger,
// I. Procaccia, Physica D 9, 189 (1983)); estimates depend on N and the fit range.
inline constexpr double henon_correlation_dimension = 1.21;

// Sprott (as above), Lorenz σ = 10, ρ = 28, β = 8/3: λ1, λ3 (λ2 = 0) and D_KY = 2 + λ1/|λ3|.
inline constexpr double lorenz_lambda1 = 0.9056;
inline constexpr double lorenz_lambda3 = -14.5723;
inline constexpr double lorenz_kaplan_yorke = 2.06215;
// Lorenz ρ = 20 (σ = 10, β = 8/3): stable foci C±, leading eigenvalue −0.1548 ± 8.709i of the
// linearisation, so λ1 = λ2 = −0.1548 (4 digits).
inline constexpr double lorenz_rho20_lambda1 = -0.1548;
// Sprott (as above), Rössler a = b = 0.2, c = 5.7: λ1, λ3 (λ2 = 0); λ1 converges slowly.
inline constexpr double rossler_lambda1 = 0.0714;
inline constexpr double rossler_lambda3 = -5.3943;

// Logistic map period doublings: r1 = 3, r2 = 1 + √6 exact (multiplier −1 of the fixed point
// and the 2-cycle); r3 = 3.5440903596 published (3.544090359551922…); r4–r6 by Newton on
// f^p(x) = x, (f^p)' = −1 (10 digits, ../shared/reference-values.md).
inline const double logistic_r2 = 1.0 + std::sqrt(6.0);
inline constexpr double logistic_r3 = 3.5440903596;
inline constexpr double logistic_r4 = 3.5644072661;
inline constexpr double logistic_r5 = 3.5687594195;
inline constexpr double logistic_r6 = 3.5696916098;
// M. J. Feigenbaum, J. Stat. Phys. 19, 25 (1978); OEIS A006890.
inline constexpr double feigenbaum_delta = 4.669201609102990671853;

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
