// SPDX-License-Identifier: MIT
#pragma once
/// Reference systems for the (bi-)Hamiltonian checks, each a CheckedSystem (structures,
/// functions, sampler, trajectory). Conventions and the findings: docs/bihamiltonian.md.
#include <string>
#include <vector>

#include "tapdyn/bihamiltonian/checks.hpp"

namespace tapdyn::bihamiltonian {

/// Open Toda lattice in Flaschka variables x = (a_1 … a_{n−1}, b_1 … b_n), dimensionless:
/// a_i = ½exp((q_i − q_{i+1})/2), b_i = −½p_i, Lax matrix L = tridiag(a, b, a),
/// ȧ_i = a_i(b_{i+1} − b_i), ḃ_i = 2(a_i² − a_{i−1}²).
/// P0 (linear): {a_i, b_i} = −a_i, {a_i, b_{i+1}} = a_i.
/// P1 (quadratic): {a_i, a_{i+1}} = ½a_i a_{i+1}, {a_i, b_i} = −a_i b_i, {a_i, b_{i+1}} = a_i b_{i+1},
/// {b_i, b_{i+1}} = 2a_i². H_k = tr L^k / k (k = 1 … n), P1∇H_k = P0∇H_{k+1}; the flow is P0∇H_2.
/// `quadratic_half` replaces the ½ of {a_i, a_{i+1}} (a negative control when ≠ ½).
/// H. Flaschka, Phys. Rev. B 9, 1924 (1974); P. A. Damianou, J. Math. Phys. 35, 5511 (1994).
CheckedSystem toda(int n, double quadratic_half = 0.5);

/// Rational Calogero–Moser system on (q_1 … q_n, p_1 … p_n), canonical bracket:
/// H = ½Σp² + g²Σ_{j<k} (q_j − q_k)^−2, Lax L_jj = p_j, L_jk = i g/(q_j − q_k) (Hermitian);
/// I_k = tr L^k / k (k = 1 … n), I_2 = H. F. Calogero, J. Math. Phys. 12, 419 (1971);
/// J. Moser, Adv. Math. 16, 197 (1975). Second structure: not built (see the docs).
CheckedSystem calogero_moser(int n, double g = 1.0);

/// KdV u_t = 2u_xxx + 12uu_x on a periodic grid of n points, length `length`, spectral
/// derivative D (GSL FFT, Nyquist mode dropped so D is skew). B0 = D, B1 = D³ + 2(UD + DU)
/// (= ∂³ + 4u∂ + 2u_x in the continuum), acting on variational derivatives; on the grid
/// P_i = B_i/Δx acts on gradients ∇H = Δx·δH. H0 = ∫u, H1 = ∫u², H2 = ∫(2u³ − u_x²),
/// H3 = ∫(5u⁴ − 10uu_x² + u_xx²), B0 δH_{k+1} = B1 δH_k. The trajectory starts from the
/// soliton u = (c/2) sech²(√c (x − x0)/2) (speed c in the frame t' = −2t).
/// F. Magri, J. Math. Phys. 19, 1156 (1978); C. S. Gardner, J. Math. Phys. 12, 1548 (1971).
CheckedSystem kdv(int n, double length = 40.0, double speed = 1.0);

/// Harmonic chain of n unit masses with unit springs and fixed ends, canonical bracket:
/// H = ½Σp² + ½Σ_{i=0}^{n}(q_{i+1} − q_i)² (q_0 = q_{n+1} = 0) and the n normal-mode energies E_m.
CheckedSystem harmonic_chain(int n);

/// Planar point vortices (lib/hamiltonian's PointVortices, seed units) with the weighted
/// bracket {x_k, y_k} = 1/γ_k: H, the angular impulse I = Σγ|z|², the linear impulse
/// Q = Σγx, P = Σγy and Q² + P². {Q, P} = Σγ, {I, Q} = −2P·…: not in involution (INFO).
CheckedSystem vortices(int n);

/// Point magnets on a line (lib/hamiltonian's PointMagnets, space dimension 1) with the
/// bracket {x_k, y_k} = 1/γ_k: H and the momentum Σγ_k y_k (conserved only without a trap).
CheckedSystem magnets(int n, double trap = 0.0);

/// The elastic (e = 1), unforced BSR column in mass coordinates (docs/bsr.md, contact closure):
/// N spheres × q cells of mass μ = m/q on a ring of length Λ = N d (1 − compression), canonical
/// (x_i cm, p_i g cm/s), H = Σp²/(2μ) + Σ (1/q)·½K1(d − q s_i)₊², s_i = x_{i+1} − x_i (erg).
/// Functions: H, total momentum, and the normal-mode energies E_m of the all-closed ring
/// (candidate higher invariants). `amplitude` < 1 keeps every contact closed (a linear chain),
/// > 1 opens contacts. Paper Theorem 2 claims a bi-Hamiltonian structure; none is given for
/// the lattice, so only the canonical one is checked (docs/bihamiltonian.md).
CheckedSystem bsr_elastic(int n_spheres, int cells_per_sphere = 2, double compression = 0.01, double amplitude = 0.5);

/// One catalogue entry: name, parameter meaning, what --n means.
struct SystemEntry {
  std::string name;
  std::string help;
};
const std::vector<SystemEntry>& catalogue();

/// Parameters the CLI may set. Each system reads those it needs.
struct SystemParameters {
  int n = 6;                ///< size: lattice sites / particles / grid points (see the catalogue)
  double coupling = 1.0;    ///< Calogero–Moser g (dimensionless)
  double trap = 0.0;        ///< magnets: harmonic trap coefficient
  double length = 40.0;     ///< KdV period L (length units of x)
  double speed = 1.0;       ///< KdV soliton speed c (x units per time unit of t' = −2t)
  int cells_per_sphere = 2; ///< bsr-elastic: q
  double compression = 0.01;  ///< bsr-elastic: ring length N d (1 − compression)
  double amplitude = 0.5;   ///< bsr-elastic: velocity amplitude in units of the closing threshold
};
/// The system by name; throws InvalidArgument naming the name and the known ones, or a bad parameter.
CheckedSystem make_system(const std::string& name, const SystemParameters& p);

}  // namespace tapdyn::bihamiltonian
