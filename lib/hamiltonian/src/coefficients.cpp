// SPDX-License-Identifier: MIT
// Coefficients of the composition and splitting methods, each with its source. Every set
// is checked by its observed order (tests/hamiltonian/order_test.cpp).
#include <cmath>

#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

namespace tapdyn::hamiltonian {

namespace {
// Palindrome w_1 … w_m, w_0, w_m … w_1 from the outer weights (outermost first) and the
// centre w_0 = 1 − 2 Σ outer (so the weights sum to 1 exactly as far as rounding allows).
std::vector<double> palindrome(std::vector<double> outer) {
  double s = 0.0;
  for (double w : outer) s += w;
  std::vector<double> all = outer;
  all.push_back(1.0 - 2.0 * s);
  for (auto it = outer.rbegin(); it != outer.rend(); ++it) all.push_back(*it);
  return all;
}
}  // namespace

std::vector<double> composition_weights(CompositionMethod m) {
  switch (m) {
    case CompositionMethod::yoshida4: {
      const double w1 = 1.0 / (2.0 - std::cbrt(2.0));
      return palindrome({w1});
    }
    case CompositionMethod::suzuki4: {
      const double p = 1.0 / (4.0 - std::cbrt(4.0));
      return palindrome({p, p});
    }
    case CompositionMethod::yoshida6:
      // Yoshida (1990) Table 1, solution A: w3, w2, w1 (outermost first); w0 = 1 − 2Σ.
      return palindrome({0.78451361047755726382, 0.23557321335935813368, -1.17767998417887100695});
    case CompositionMethod::kahan_li6:
      // Kahan & Li (1997), s = 9; 20 digits as printed in HLW (2006), Sec. V.3.2.
      return palindrome({0.39216144400731413928, 0.33259913678935943860, -0.70624617255763935981,
                         0.08221359629355080023});
    case CompositionMethod::yoshida8:
      // Yoshida (1990) Table 2, solution D: w7 … w1 (outermost first); w0 = 1 − 2Σ.
      return palindrome({0.914844246229740, 0.253693336566229, -1.44485223686048, -0.158240635368243,
                         1.93813913762276, -1.96061023297549, 0.102799849391985});
    case CompositionMethod::kahan_li8:
      // Kahan & Li (1997), s = 17; as printed in HLW (2006), Sec. V.3.2.
      return palindrome({0.13020248308889008088, 0.56116298177510838456, -0.38947496264484728641,
                         0.15884190655515560090, -0.39590389413323757734, 0.18453964097831570709,
                         0.25837438768632204729, 0.29501172360931029887});
  }
  return {1.0};
}

unsigned short composition_order(CompositionMethod m) {
  switch (m) {
    case CompositionMethod::yoshida4:
    case CompositionMethod::suzuki4: return 4;
    case CompositionMethod::yoshida6:
    case CompositionMethod::kahan_li6: return 6;
    case CompositionMethod::yoshida8:
    case CompositionMethod::kahan_li8: return 8;
  }
  return 2;
}

std::string_view to_string(CompositionMethod m) {
  switch (m) {
    case CompositionMethod::yoshida4: return "yoshida4";
    case CompositionMethod::suzuki4: return "suzuki4";
    case CompositionMethod::yoshida6: return "yoshida6";
    case CompositionMethod::kahan_li6: return "kahan-li6";
    case CompositionMethod::yoshida8: return "yoshida8";
    case CompositionMethod::kahan_li8: return "kahan-li8";
  }
  return "?";
}

DriftKickCoefficients stormer_verlet_coefficients() { return {{0.5, 0.5}, {1.0}, 2}; }

DriftKickCoefficients pefrl_coefficients() {
  // Omelyan, Mryglod & Folk (2002): a position-first scheme, so the kick
  // sequence starts and ends with 0 (no kick) around the five drifts.
  const double xi = 0.1786178958448091, lambda = -0.2123418310626054, chi = -0.06626458266981849;
  return {{0.0, 0.5 * (1.0 - 2.0 * lambda), lambda, lambda, 0.5 * (1.0 - 2.0 * lambda), 0.0},
          {xi, chi, 1.0 - 2.0 * (chi + xi), chi, xi},
          4};
}

DriftKickCoefficients blanes_moan_s6_coefficients() {
  // Blanes & Moan (2002): the Runge-Kutta-Nystrom method SRKN_6^b, six stages, order 4,
  // sequence B(b1) A(a1) B(b2) A(a2) B(b3) A(a3) B(b4) A(a3) B(b3) A(a2) B(b2) A(a1) B(b1)
  // (B: kick, A: drift). The observed order in tests/hamiltonian/order_test.cpp is 4.00.
  const double b1 = 0.0792036964311957, b2 = 0.353172906049774, b3 = -0.0420650803577195;
  const double b4 = 1.0 - 2.0 * (b1 + b2 + b3);
  const double a1 = 0.209515106613362, a2 = -0.143851773179818, a3 = 0.5 - a1 - a2;
  return {{b1, b2, b3, b4, b3, b2, b1}, {a1, a2, a3, a3, a2, a1}, 4};
}

}  // namespace tapdyn::hamiltonian
