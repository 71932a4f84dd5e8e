// SPDX-License-Identifier: MIT
#pragma once
/// Symmetric compositions Φ_h = Ψ_{w_1 h} ∘ … ∘ Ψ_{w_s h} of a symmetric 2nd-order step Ψ.
#include <string_view>
#include <vector>

#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"

namespace tapdyn::hamiltonian {

/// The composition methods with sourced weights. Each is checked by its observed order
/// in tests/hamiltonian/order_test.cpp (the test that the digits are right).
enum class CompositionMethod {
  yoshida4,   ///< triple jump, 3 stages, order 4: w1 = w3 = 1/(2 − 2^{1/3}), w2 = −2^{1/3} w1 (Yoshida 1990; M. Creutz, A. Gocksch, Phys. Rev. Lett. 63, 9 (1989))
  suzuki4,    ///< 5 stages, order 4: p = 1/(4 − 4^{1/3}), (p, p, 1 − 4p, p, p); M. Suzuki, Phys. Lett. A 146, 319 (1990)
  yoshida6,   ///< 7 stages, order 6: Yoshida's solution A; H. Yoshida, Phys. Lett. A 150, 262 (1990), Table 1
  kahan_li6,  ///< 9 stages, order 6: W. Kahan, R.-C. Li, Math. Comp. 66, 1089 (1997); digits as in HLW Sec. V.3.2
  yoshida8,   ///< 15 stages, order 8: Yoshida's solution D; Yoshida (1990), Table 2
  kahan_li8,  ///< 17 stages, order 8: Kahan & Li (1997); digits as in HLW Sec. V.3.2
};

/// Stage weights w_1 … w_s (palindromic, summing to 1) and the order of the method.
std::vector<double> composition_weights(CompositionMethod m);
unsigned short composition_order(CompositionMethod m);
std::string_view to_string(CompositionMethod m);

/// A composition of any symmetric 2nd-order stepper `Base` (DriftKick with Störmer–Verlet,
/// ImplicitMidpoint, PairSplitting). Symplectic and symmetric when Base is. Cost: s base steps.
template <class Base>
class Composition : public StepperTypes {
 public:
  using composed_type = Base;  ///< the base step (a composition applies where its base does)
  explicit Composition(CompositionMethod m, Base base = Base{})
      : base_(std::move(base)), w_(composition_weights(m)), order_(composition_order(m)) {}
  order_type order() const { return order_; }
  const Base& base() const { return base_; }

  template <class System>
  void do_step(const System& sys, state_type& x, time_type t, time_type dt) {
    converged_ = true;
    for (double w : w_) {
      base_.do_step(sys, x, t, w * dt);
      if constexpr (requires { base_.converged(); }) converged_ = converged_ && base_.converged();
      t += w * dt;
    }
  }
  /// False if an implicit base step failed to converge in the last do_step.
  bool converged() const { return converged_; }

 private:
  Base base_;
  std::vector<double> w_;
  order_type order_;
  bool converged_ = true;
};

}  // namespace tapdyn::hamiltonian
