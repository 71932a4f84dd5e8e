// SPDX-License-Identifier: MIT
#pragma once
/// Walton–Braun normal contact: a loading spring K1 and a stiffer unloading/reloading spring K2.
/// O. R. Walton and R. L. Braun, J. Rheol. 30, 949 (1986), doi:10.1122/1.549893.

namespace tapdyn::dem {

/// Force of one Walton–Braun contact for overlap δ (cm), updating the contact's memory δmax:
/// δ <= 0: no contact, δmax is reset (the spheres have separated geometrically);
/// δ >= δmax: loading, F = K1 δ and δmax = δ;
/// otherwise unloading or reloading, F = max(0, K2 (δ − δ0)) with δ0 = δmax (1 − K1/K2).
/// δmax is not reset when the force vanishes at δ = δ0 (only at δ <= 0).
/// `one_minus_ratio` is 1 − K1/K2. Restitution e = √(K1/K2). Returns dyn (g cm/s²).
inline double walton_braun_force(double delta, double& delta_max, double k1, double k2, double one_minus_ratio) {
  if (delta <= 0.0) {
    delta_max = 0.0;
    return 0.0;
  }
  if (delta >= delta_max) {
    delta_max = delta;
    return k1 * delta;
  }
  const double f = k2 * (delta - delta_max * one_minus_ratio);
  return f > 0.0 ? f : 0.0;
}

/// Recoverable elastic energy (erg) of a contact at overlap δ with memory δmax (δmax already
/// updated for δ): K2 (δ − δ0)²/2 for δ > δ0, else 0. On the loading branch this is
/// (K1²/K2) δ²/2 = e² K1 δ²/2; the rest of the work K1 δ²/2 is what the contact will dissipate.
inline double walton_braun_energy(double delta, double delta_max, double k2, double one_minus_ratio) {
  const double s = delta - delta_max * one_minus_ratio;
  return (delta > 0.0 && s > 0.0) ? 0.5 * k2 * s * s : 0.0;
}

}  // namespace tapdyn::dem
