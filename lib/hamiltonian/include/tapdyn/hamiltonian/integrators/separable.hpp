// SPDX-License-Identifier: MIT
#pragma once
/// Explicit partitioned (drift–kick) schemes for separable H = ½Σγ|y|² + V(x):
/// Störmer–Verlet, PEFRL and Blanes–Moan S6 (six stages, order 4).
#include <vector>

#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"

namespace tapdyn::hamiltonian {

/// A palindromic drift–kick sequence: kick(b_0 h) drift(a_0 h) kick(b_1 h) … drift(a_{m−1} h) kick(b_m h),
/// with drift x ← x + τ y and kick y ← y + τ a(x). Every piece is the exact flow of T or V,
/// so the scheme is symplectic; palindromic coefficients make it symmetric.
struct DriftKickCoefficients {
  std::vector<double> kick;   ///< b_0 … b_m (m + 1 values; a leading or trailing 0 skips the kick)
  std::vector<double> drift;  ///< a_0 … a_{m−1}
  unsigned short order = 2;
};

/// Störmer–Verlet (velocity Verlet, kick–drift–kick): b = (½, ½), a = (1); order 2.
/// L. Verlet, Phys. Rev. 159, 98 (1967); Hairer, Lubich & Wanner, Acta Numerica 12, 399 (2003).
DriftKickCoefficients stormer_verlet_coefficients();
/// PEFRL, position-extended Forest–Ruth-like, order 4 with 4 force evaluations:
/// drifts (ξ, χ, 1 − 2(χ + ξ), χ, ξ), kicks ((1 − 2λ)/2, λ, λ, (1 − 2λ)/2) with
/// ξ = 0.1786178958448091, λ = −0.2123418310626054, χ = −0.06626458266981849.
/// I. P. Omelyan, I. M. Mryglod, R. Folk, Comput. Phys. Commun. 146, 188 (2002).
DriftKickCoefficients pefrl_coefficients();
/// Blanes–Moan S6 = SRKN_6^b: the six-stage Runge–Kutta–Nyström splitting of order 4 with a
/// small error constant (valid because T is quadratic in y); kicks (b1, b2, b3, b4, b3, b2, b1),
/// drifts (a1, a2, a3, a3, a2, a1), b = (0.0792036964311957, 0.353172906049774,
/// −0.0420650803577195, 1 − 2Σ), a = (0.209515106613362, −0.143851773179818, ½ − a1 − a2).
/// "S6" is the number of stages: the order is 4 (observed 4.00 in the order test).
/// S. Blanes, P. C. Moan, J. Comput. Appl. Math. 142, 313 (2002) (method SRKN_6^b).
DriftKickCoefficients blanes_moan_s6_coefficients();

/// A drift–kick stepper for separable systems (PointMagnets), modelling odeint's Stepper.
class DriftKick : public StepperTypes {
 public:
  explicit DriftKick(DriftKickCoefficients c = stormer_verlet_coefficients()) : c_(std::move(c)) {}
  order_type order() const { return c_.order; }

  template <separable_system System>
  void do_step(const System& sys, state_type& x, time_type, time_type dt) {
    const Eigen::Index m = sys.n_positions();
    acc_.resize(m);
    for (std::size_t i = 0; i < c_.kick.size(); ++i) {
      if (c_.kick[i] != 0.0) {
        sys.acceleration(x.head(m), acc_);
        x.tail(m) += (c_.kick[i] * dt) * acc_;
      }
      if (i < c_.drift.size()) x.head(m) += (c_.drift[i] * dt) * x.tail(m);
    }
  }

 private:
  DriftKickCoefficients c_;
  Eigen::VectorXd acc_;
};

}  // namespace tapdyn::hamiltonian
