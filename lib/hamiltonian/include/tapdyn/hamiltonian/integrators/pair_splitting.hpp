// SPDX-License-Identifier: MIT
#pragma once
/// Explicit symplectic splitting of the point-vortex Hamiltonian into exactly solvable pairs.
#include <cmath>

#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

namespace tapdyn::hamiltonian {

namespace detail {
/// Exact flow for time h of the two-vortex Hamiltonian H_jk = −c γ_j γ_k log|z_j − z_k|:
/// the separation r = z_k − z_j rotates rigidly at Ω = c(γ_j + γ_k)/|r|² about the centre
/// of vorticity, which stays fixed (or, for γ_j = −γ_k, both translate at i c γ_j r/|r|²).
/// Written as z_j ← z_j − γ_k Δ, z_k ← z_k + γ_j Δ with Δ = r (e^{iθ} − 1)/(γ_j + γ_k),
/// θ = Ωh, evaluated as Δ = r c h/|r|² · (e^{iθ} − 1)/θ: one formula for both cases,
/// with no cancellation when γ_j + γ_k is small (the centre is then far away).
inline void pair_flow(double gj, double gk, double c, double h, double* zj, double* zk) {
  const double rx = zk[0] - zj[0], ry = zk[1] - zj[1];
  const double r2 = rx * rx + ry * ry;
  const double theta = c * (gj + gk) * h / r2;
  double px = 0.0, py = 1.0;  // (e^{iθ} − 1)/θ → i as θ → 0
  if (theta != 0.0) {
    const double s = std::sin(0.5 * theta);
    px = -2.0 * s * s / theta;
    py = std::sin(theta) / theta;
  }
  const double f = c * h / r2;
  const double dx = f * (rx * px - ry * py), dy = f * (rx * py + ry * px);
  zj[0] -= gk * dx;
  zj[1] -= gk * dy;
  zk[0] += gj * dx;
  zk[1] += gj * dy;
}
/// Exact flow of one BEC trap term: vortex k rotates by θ = ω_k h about the trap centre
/// (|z_k| is invariant under its own trap term, so ω_k is constant along the flow).
inline void trap_flow(const BecVortices& s, int k, double h, double* z) {
  const double theta = s.precession_rate(k, z[0] * z[0] + z[1] * z[1]) * h;
  const double cs = std::cos(theta), sn = std::sin(theta);
  const double x = z[0], y = z[1];
  z[0] = cs * x - sn * y;
  z[1] = sn * x + cs * y;
}
}  // namespace detail

/// Strang-symmetrised pair splitting for PointVortices and BecVortices, order 2:
/// Φ_h = φ_1(h/2) ∘ … ∘ φ_m(h/2) ∘ φ_m(h/2) ∘ … ∘ φ_1(h/2) over the exact flows φ of the
/// N(N−1)/2 pair Hamiltonians (and, for the BEC, the N trap terms). Explicit, symplectic,
/// symmetric; every piece conserves the linear impulse Σγz (pairs) and the angular
/// impulse Σγ|z|² exactly, so the scheme does too, to round-off. Compose it to order
/// 4 and 6 with Composition<PairSplitting>. Cost: N(N−1) pair flows (trigonometric) per step,
/// serial (the pieces do not commute). Splitting and composition theory:
/// R. I. McLachlan, G. R. W. Quispel, Acta Numerica 11, 341 (2002).
class PairSplitting : public StepperTypes {
 public:
  order_type order() const { return 2; }

  void do_step(const PointVortices& s, state_type& z, time_type, time_type dt) {
    sweep(s, z, 0.5 * dt, true);
    sweep(s, z, 0.5 * dt, false);
  }
  void do_step(const BecVortices& s, state_type& z, time_type, time_type dt) {
    const int n = s.n_particles();
    for (int k = 0; k < n; ++k) detail::trap_flow(s, k, 0.5 * dt, z.data() + 2 * k);
    sweep(s.vortices, z, 0.5 * dt, true);
    sweep(s.vortices, z, 0.5 * dt, false);
    for (int k = n - 1; k >= 0; --k) detail::trap_flow(s, k, 0.5 * dt, z.data() + 2 * k);
  }

 private:
  static void sweep(const PointVortices& s, state_type& z, double h, bool forward) {
    const int n = s.n_particles();
    const double c = s.coupling();
    double* p = z.data();
    const auto& g = s.gamma;
    if (forward) {
      for (int j = 0; j < n; ++j)
        for (int k = j + 1; k < n; ++k)
          detail::pair_flow(g[static_cast<std::size_t>(j)], g[static_cast<std::size_t>(k)], c, h, p + 2 * j, p + 2 * k);
    } else {
      for (int j = n - 1; j >= 0; --j)
        for (int k = n - 1; k > j; --k)
          detail::pair_flow(g[static_cast<std::size_t>(j)], g[static_cast<std::size_t>(k)], c, h, p + 2 * j, p + 2 * k);
    }
  }
};

}  // namespace tapdyn::hamiltonian
