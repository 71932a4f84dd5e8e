// SPDX-License-Identifier: MIT
#pragma once
/// Hamiltonian particle systems with a γ-weighted bracket (paper Sec. 4.2, eqs. 11–13):
/// planar point vortices, point magnets in R^n and vortices in a trapped Bose–Einstein
/// condensate. Systems are small values; evaluation changes nothing. The interaction
/// sums are O(N²), parallel over particles with OpenMP for large N, and each output
/// element is summed by one thread in a fixed order, so results do not depend on the
/// number of threads. Derivations and conventions: docs/hamiltonian.md.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tapdyn::hamiltonian {

/// Planar point vortices (Kirchhoff–Helmholtz). State z = (x_1, y_1, …, x_N, y_N).
/// Seed normalisation: H = −c Σ_{j<k} γ_j γ_k log|z_j − z_k|, ż_k = i c Σ_{j≠k} γ_j / conj(z_k − z_j),
/// i.e. γ_k ẋ_k = ∂H/∂y_k, γ_k ẏ_k = −∂H/∂x_k, with c = 1 (seed units) or c = 1/(2π)
/// (Kirchhoff units, γ = circulation Γ). Non-separable. Conserves H, the linear impulse
/// Σγ_k z_k and the angular impulse Σγ_k |z_k|².
/// H. Aref, Phys. Fluids 22, 393 (1979); P. K. Newton, The N-Vortex Problem (Springer 2001).
/// See also: BecVortices, PairSplitting.
struct PointVortices {
  using State = Eigen::VectorXd;
  std::vector<double> gamma;     ///< vortex strengths γ_k (seed units) or circulations Γ_k (Kirchhoff units)
  bool kirchhoff_units = false;  ///< false: c = 1 (seed); true: c = 1/(2π)

  int n_particles() const { return static_cast<int>(gamma.size()); }
  int dimension() const { return 2 * n_particles(); }
  double coupling() const;  ///< c
  /// odeint System: dzdt = ż.
  void operator()(const State& z, State& dzdt, double t) const;
};

/// Point magnets in R^n (n = 1, 2, 3) with 1/r forces, paper eq. 11:
/// H0 = ½ Σ γ_k |y_k|² − Σ_{j<k} γ_j γ_k log|x_j − x_k| + trap Σ |x_k|²/2, bracket
/// {f, g} = Σ γ_k⁻¹ (f_{y_k} g_{x_k} − f_{x_k} g_{y_k}), so ẋ_k = y_k,
/// ẏ_k = Σ_{j≠k} γ_j (x_k − x_j)/|x_k − x_j|² − trap x_k / γ_k.
/// Separable: p_k = γ_k y_k is the momentum and γ_k acts as a mass.
/// State (x_1 … x_N, y_1 … y_N), each a block of n coordinates (positions first).
/// Conserves H; the linear momentum Σγ_k y_k without the trap; the angular momentum
/// Σγ_k x_k × y_k for n ≥ 2. D. Blackmore et al. (paper ref. 40).
struct PointMagnets {
  using State = Eigen::VectorXd;
  std::vector<double> gamma;  ///< strengths per unit mass γ_k (they also act as masses)
  int space_dimension = 1;    ///< n, 1 ≤ n ≤ 3
  double trap = 0.0;          ///< coefficient of the harmonic trap term trap·Σ|x_k|²/2 (0: none)

  int n_particles() const { return static_cast<int>(gamma.size()); }
  int n_positions() const { return n_particles() * space_dimension; }
  int dimension() const { return 2 * n_positions(); }
  /// odeint System.
  void operator()(const State& s, State& dsdt, double t) const;
  /// Acceleration a = ẏ at positions q (size n_positions()), for the separable schemes.
  void acceleration(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> a) const;
};

/// Vortices in a trapped quasi-2D Bose–Einstein condensate, paper eqs. 12–13:
/// H = Φ(z) − c Σ_{j<k} γ_j γ_k log|z_j − z_k| with the trap term
/// Φ = Σ_k (γ_k² ω0 R²/2) log(1 − |z_k|²/R²). The power γ_k² makes each vortex precess
/// alone at ω_k = γ_k ω0 / (1 − r_k²/R²), in the sense of its own circulation (an antivortex
/// precesses backwards) while H stays conserved; see docs/hamiltonian.md. The trap breaks
/// translations: H and the angular impulse are conserved, the linear impulse is not.
/// Precession model: Fetter & Svidzinsky, J. Phys. Condens. Matter 13, R135 (2001);
/// Middelkamp et al., Phys. Rev. A 84, 011605 (2011); the paper's quasi-2D model (its ref. 42).
struct BecVortices {
  using State = Eigen::VectorXd;
  PointVortices vortices;     ///< strengths and interaction normalisation
  double omega0 = 1.0;        ///< precession rate at the trap centre (per unit γ)
  double radius = 1.0;        ///< Thomas–Fermi radius R (length unit); vortices need |z_k| < R

  int n_particles() const { return vortices.n_particles(); }
  int dimension() const { return vortices.dimension(); }
  /// Precession angular velocity of vortex k alone at squared radius r2.
  double precession_rate(int k, double r2) const;
  void operator()(const State& z, State& dzdt, double t) const;
};

/// The invariants monitored by `tapdyn invariants`.
struct Invariants {
  double energy = 0.0;                ///< H
  std::array<double, 3> linear{};     ///< vortices: (Σγx, Σγy, 0); magnets: Σγ_k y_k (momentum)
  std::array<double, 3> angular{};    ///< vortices: (Σγ|z|², 0, 0); magnets: Σγ_k x_k × y_k (n = 2: z component only)
};

/// Which invariants a system conserves exactly (in the flow).
struct Conserved {
  bool energy = true;
  bool linear = true;
  bool angular = true;
};

double hamiltonian(const PointVortices& s, const Eigen::VectorXd& z);
double hamiltonian(const PointMagnets& s, const Eigen::VectorXd& z);
double hamiltonian(const BecVortices& s, const Eigen::VectorXd& z);
Invariants invariants(const PointVortices& s, const Eigen::VectorXd& z);
Invariants invariants(const PointMagnets& s, const Eigen::VectorXd& z);
Invariants invariants(const BecVortices& s, const Eigen::VectorXd& z);
Conserved conserved(const PointVortices& s);
Conserved conserved(const PointMagnets& s);
Conserved conserved(const BecVortices& s);

/// The γ-weighted symplectic form Ω of the system's bracket, as a dense matrix:
/// vortices dx_k∧dy_k weighted γ_k; magnets dx∧dp with p = γ y. A step map M is
/// symplectic iff MᵀΩM = Ω.
Eigen::MatrixXd symplectic_form(const PointVortices& s);
Eigen::MatrixXd symplectic_form(const PointMagnets& s);
Eigen::MatrixXd symplectic_form(const BecVortices& s);

/// Hessian of the magnets' potential V = −Σγ_jγ_k log|x_j − x_k| + trap Σ|x_k|²/2 at q.
Eigen::MatrixXd potential_hessian(const PointMagnets& s, const Eigen::VectorXd& q);

/// Why the state is outside the system's domain, naming the particles (coincident
/// particles: a log singularity; a BEC vortex at or beyond R; non-finite coordinates);
/// nullopt if it is fine. O(N²).
std::optional<std::string> singularity(const PointVortices& s, const Eigen::VectorXd& z);
std::optional<std::string> singularity(const PointMagnets& s, const Eigen::VectorXd& z);
std::optional<std::string> singularity(const BecVortices& s, const Eigen::VectorXd& z);

/// Throws InvalidArgument unless the parameters and the state's size fit the system.
void validate(const PointVortices& s);
void validate(const PointMagnets& s);
void validate(const BecVortices& s);

/// Total strength Σγ_k; centre of vorticity Σγ_k z_k / Σγ_k (throws InvalidArgument
/// naming the sum when Σγ_k = 0, where the centre is undefined).
double total_strength(const std::vector<double>& gamma);
std::array<double, 2> centre_of_vorticity(const PointVortices& s, const Eigen::VectorXd& z);

}  // namespace tapdyn::hamiltonian
