// SPDX-License-Identifier: MIT
// The elastic (e = 1), unforced BSR column in mass coordinates: a Hamiltonian lattice.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>

#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bihamiltonian {

namespace {
struct Lattice {
  int cells;       // M = N q
  double mu;       // cell mass m/q (g)
  double k;        // K1 (dyn/cm)
  double q;        // cells per sphere
  double d;        // sphere diameter (cm)
  double period;   // Λ = N d (1 − ε): the ring's length (cm)
  // bond i joins cell i and i+1 (cell M is cell 0 shifted by Λ); s_i = x_{i+1} − x_i.
  template <class V>
  auto bond(const V& x, int i) const {
    using T = typename V::Scalar;
    return i + 1 < cells ? T(x(i + 1) - x(i)) : T(x(0) + period - x(i));
  }
};
}  // namespace

CheckedSystem bsr_elastic(int n_spheres, int cells_per_sphere, double compression, double amplitude) {
  if (n_spheres < 2 || n_spheres > 16)
    throw InvalidArgument("bsr-elastic: n = " + std::to_string(n_spheres) + "; must be in [2, 16]");
  if (cells_per_sphere < 1 || cells_per_sphere > 4)
    throw InvalidArgument("bsr-elastic: cells per sphere = " + std::to_string(cells_per_sphere) + "; must be in [1, 4]");
  if (!std::isfinite(compression) || !(compression > 0.0) || !(compression < 0.5))
    throw InvalidArgument("bsr-elastic: compression = " + format_double(compression) + "; must be in (0, 0.5)");
  if (!std::isfinite(amplitude) || !(amplitude > 0.0) || amplitude > 100.0)
    throw InvalidArgument("bsr-elastic: amplitude = " + format_double(amplitude) + "; must be in (0, 100]");
  // docs/bsr.md defaults: d = 0.2 cm, density 2.5 g/cm³, K1 = 1e8 dyn/cm, m0 = 1; e = 1 so D̄ = 1.
  const double d = 0.2, density = 2.5, k1 = 1e8;
  const double m = density * std::numbers::pi * d * d * d / 6.0;
  const int q = cells_per_sphere, cells = n_spheres * q;
  const Lattice lat{cells, m / q, k1, static_cast<double>(q), d, n_spheres * d * (1.0 - compression)};
  CheckedSystem s;
  s.name = "bsr-elastic";
  s.description = "elastic BSR column in mass coordinates (contact closure, e = 1, no gravity, no floor), N = " +
                  std::to_string(n_spheres) + " spheres x q = " + std::to_string(q) +
                  " cells on a ring of length N d (1 - " + format_double(compression) +
                  "); state (x_i cm, p_i g cm/s); d = 0.2 cm, K1 = 1e8 dyn/cm, rho_s = 2.5 g/cm^3";
  s.dimension = 2 * cells;
  s.structures.push_back(constant_structure("P0 canonical", canonical_matrix(cells)));
  // H = Σ p²/(2μ) + Σ_i (1/q) ½ K1 (d − q s_i)₊²  (erg): docs/bsr.md's contact closure at D̄ = 1.
  s.functions.push_back(automatic_function("H", [lat](const auto& z) {
    using T = typename std::decay_t<decltype(z)>::Scalar;
    T h = T(0.0);
    for (int i = 0; i < lat.cells; ++i) {
      h += z(lat.cells + i) * z(lat.cells + i) / (2.0 * lat.mu);
      const T gap = lat.d - lat.q * lat.bond(z, i);
      if (gap > 0.0) h += 0.5 * lat.k / lat.q * gap * gap;
    }
    return h;
  }));
  s.functions.push_back(automatic_function("Ptot", [lat](const auto& z) {
    using T = typename std::decay_t<decltype(z)>::Scalar;
    T v = T(0.0);
    for (int i = 0; i < lat.cells; ++i) v += z(lat.cells + i);
    return v;
  }));
  // Σ|p_i|: the total momentum of the initial data is 0, so its drift is judged against the momenta it sums.
  s.functions.back().magnitude = [lat](const Eigen::VectorXd& z) { return z.tail(lat.cells).cwiseAbs().sum(); };
  // Candidate higher invariants: the energies of the normal modes of the all-contacts-closed ring,
  // E_m = |p̂_m|²/(2μ) + ½ω_m² μ |x̂_m|² (real Fourier modes of the displacements). They are exact
  // invariants of the linear ring; whether the lattice keeps them is what the check measures.
  const double stiff = k1 * q;  // bond stiffness ∂²V/∂s² = K1 q while closed
  const double spacing = lat.period / cells;
  for (int mode = 1; mode <= cells / 2; ++mode) {
    Eigen::VectorXd c(cells), sn(cells);
    for (int i = 0; i < cells; ++i) {
      c(i) = std::sqrt(2.0 / cells) * std::cos(2.0 * std::numbers::pi * mode * i / cells);
      sn(i) = std::sqrt(2.0 / cells) * std::sin(2.0 * std::numbers::pi * mode * i / cells);
    }
    const bool nyquist = 2 * mode == cells;
    if (nyquist) c /= std::sqrt(2.0);
    const double w2 = 2.0 * stiff / lat.mu * (1.0 - std::cos(2.0 * std::numbers::pi * mode / cells));
    s.functions.push_back(automatic_function("E" + std::to_string(mode), [lat, c, sn, w2, spacing, nyquist](const auto& z) {
      using T = typename std::decay_t<decltype(z)>::Scalar;
      const T zero = 0.0 * z(0);  // a zero carrying a (zero) derivative vector of the right size for AD
      T qc = zero, qs = zero, pc = zero, ps = zero;
      for (int i = 0; i < lat.cells; ++i) {
        const T u = z(i) - spacing * i;  // displacement from the uniform ring
        qc += c(i) * u;
        pc += c(i) * z(lat.cells + i);
        if (!nyquist) {
          qs += sn(i) * u;
          ps += sn(i) * z(lat.cells + i);
        }
      }
      return T((pc * pc + ps * ps) / (2.0 * lat.mu) + 0.5 * lat.mu * w2 * (qc * qc + qs * qs));
    }));
  }
  const double omega_max = 2.0 * std::sqrt(stiff / lat.mu);
  // Velocity scale: a mode of amplitude `amplitude`·(compression·d/q) in the bond strain; amplitude < 1
  // keeps every contact closed (a linear ring), > 1 opens contacts.
  const double v0 = amplitude * compression * (d / q) * std::sqrt(stiff / lat.mu);
  const int dim = s.dimension;
  s.sample = [lat, spacing, v0, dim](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.1, 0.1), up(-1.0, 1.0);
    Eigen::VectorXd z(dim);
    for (int i = 0; i < lat.cells; ++i) z(i) = spacing * (i + u(rng) * 0.01);
    for (int i = 0; i < lat.cells; ++i) z(lat.cells + i) = lat.mu * v0 * up(rng);
    return z;
  };
  s.initial = Eigen::VectorXd::Zero(dim);
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> up(-1.0, 1.0);
  Eigen::VectorXd v(cells);
  for (auto& x : v) x = up(rng);
  v.array() -= v.mean();  // zero total momentum: the ring does not drift
  v *= v0 / v.cwiseAbs().maxCoeff();
  for (int i = 0; i < cells; ++i) {
    s.initial(i) = spacing * i;
    s.initial(cells + i) = lat.mu * v(i);
  }
  s.flow_function = 0;
  s.dt = 0.05 / omega_max;  // ω_max h = 0.05: (ω h)⁶ ≈ 1.6e-8 per unit phase; ample for 1e-10 on smooth stretches
  s.duration = 4000 * s.dt;
  s.notes = {"Hamiltonian of the mass-coordinate discretisation (docs/bsr.md, contact closure) at e = 1, no gravity, no floor,",
             "on a ring (periodic in the mass coordinate) so the column neither falls nor flies apart; canonical bracket",
             "E_m: normal-mode energies of the all-closed linear ring (candidate higher invariants)",
             "paper Theorem 2 (Blackmore et al., its ref. 35): no second Poisson structure for the discrete model is given"};
  return s;
}

}  // namespace tapdyn::bihamiltonian
