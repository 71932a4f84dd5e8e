// SPDX-License-Identifier: MIT
// Systems with a constant bracket: the harmonic chain and lib/hamiltonian's vortices and magnets.
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

namespace tapdyn::bihamiltonian {

namespace {
/// The conservation trajectory of a canonical system: from sample(seed) along H's flow
/// (functions[0]), step dt for `duration`, and the note on what is conserved.
CheckedSystem with_trajectory(CheckedSystem s, std::uint64_t seed, double dt, double duration, std::string note) {
  s.initial = s.sample(seed);
  s.flow_function = 0;
  s.dt = dt;
  s.duration = duration;
  s.notes = {std::move(note)};
  return s;
}

/// H of a lib/hamiltonian system as an analytic function (its gradient is the caller's).
template <class System>
Function hamiltonian_of(const System& sys) {
  Function h;
  h.name = "H";
  h.source = DerivativeSource::analytic;
  h.value = [sys](const Eigen::VectorXd& z) { return hamiltonian::hamiltonian(sys, z); };
  return h;
}
}  // namespace

CheckedSystem harmonic_chain(int n) {
  if (n < 1 || n > 64) throw InvalidArgument("harmonic-chain: n = " + std::to_string(n) + "; must be in [1, 64]");
  CheckedSystem s;
  s.name = "harmonic-chain";
  s.description = "harmonic chain, n = " + std::to_string(n) + " unit masses, unit springs, fixed ends; canonical (q, p)";
  s.dimension = 2 * n;
  s.structures.push_back(constant_structure("P0 canonical", canonical_matrix(n)));
  // H by AD (exercises the automatic path); modes: v_m(i) = √(2/(n+1)) sin(π m (i+1)/(n+1)),
  // ω_m² = 2 − 2cos(π m/(n+1)), E_m = ½(v_m·p)² + ½ω_m²(v_m·q)².
  s.functions.push_back(automatic_function("H", [n](const auto& x) {
    using T = typename std::decay_t<decltype(x)>::Scalar;
    T h = T(0.0);
    for (int i = 0; i < n; ++i) h += 0.5 * x(n + i) * x(n + i);
    for (int i = 0; i <= n; ++i) {
      const T left = i > 0 ? T(x(i - 1)) : T(0.0);
      const T right = i < n ? T(x(i)) : T(0.0);
      h += 0.5 * (right - left) * (right - left);
    }
    return h;
  }));
  for (int m = 1; m <= n; ++m) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = std::sqrt(2.0 / (n + 1)) * std::sin(std::numbers::pi * m * (i + 1) / (n + 1));
    const double w2 = 2.0 - 2.0 * std::cos(std::numbers::pi * m / (n + 1));
    s.functions.push_back(automatic_function("E" + std::to_string(m), [n, v, w2](const auto& x) {
      using T = typename std::decay_t<decltype(x)>::Scalar;
      T q = T(0.0), p = T(0.0);
      for (int i = 0; i < n; ++i) {
        q += v(i) * x(i);
        p += v(i) * x(n + i);
      }
      return T(0.5 * p * p + 0.5 * w2 * q * q);
    }));
  }
  s.sample = [n](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd x(2 * n);
    for (auto& c : x) c = u(rng);
    return x;
  };
  return with_trajectory(std::move(s), 12345, 0.05, 20.0,
                         "constant bracket: Jacobi holds identically; quadratic invariants are conserved exactly by Gauss-Legendre");
}

namespace {
// ∂H from the library's vector field: for the bracket {x_k, y_k} = 1/γ_k, ẋ_k = ∂H/∂y_k / γ_k and
// ẏ_k = −∂H/∂x_k / γ_k, so ∇H = (−γẏ, γẋ) per particle.
Eigen::MatrixXd weighted_matrix(const std::vector<double>& gamma, bool interleaved) {
  const int n = static_cast<int>(gamma.size());
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int k = 0; k < n; ++k) {
    const int i = interleaved ? 2 * k : k, j = interleaved ? 2 * k + 1 : n + k;
    p(i, j) = 1.0 / gamma[static_cast<std::size_t>(k)];
    p(j, i) = -p(i, j);
  }
  return p;
}
}  // namespace

CheckedSystem vortices(int n) {
  if (n < 2 || n > 64) throw InvalidArgument("vortices: n = " + std::to_string(n) + "; must be in [2, 64]");
  hamiltonian::PointVortices pv;
  for (int k = 0; k < n; ++k) pv.gamma.push_back(1.0 + 0.25 * k);  // unequal strengths: a genuine weighting
  CheckedSystem s;
  s.name = "vortices";
  s.description = "point vortices (lib/hamiltonian, seed units), n = " + std::to_string(n) +
                  ", gamma_k = 1 + k/4, state (x_1, y_1, ...), bracket {x_k, y_k} = 1/gamma_k";
  s.dimension = 2 * n;
  s.structures.push_back(constant_structure("P0 weighted", weighted_matrix(pv.gamma, true)));
  Function h = hamiltonian_of(pv);
  h.gradient = [pv](const Eigen::VectorXd& z) {
    Eigen::VectorXd f(z.size());
    pv(z, f, 0.0);
    Eigen::VectorXd g(z.size());
    for (int k = 0; k < pv.n_particles(); ++k) {
      const double gk = pv.gamma[static_cast<std::size_t>(k)];
      g(2 * k) = -gk * f(2 * k + 1);
      g(2 * k + 1) = gk * f(2 * k);
    }
    return g;
  };
  s.functions.push_back(h);
  const auto gamma = pv.gamma;
  s.functions.push_back(automatic_function("I", [gamma](const auto& z) {
    using T = typename std::decay_t<decltype(z)>::Scalar;
    T v = T(0.0);
    for (std::size_t k = 0; k < gamma.size(); ++k) v += gamma[k] * (z(2 * k) * z(2 * k) + z(2 * k + 1) * z(2 * k + 1));
    return v;
  }));
  for (int c = 0; c < 2; ++c)
    s.functions.push_back(automatic_function(c == 0 ? "Q" : "P", [gamma, c](const auto& z) {
      using T = typename std::decay_t<decltype(z)>::Scalar;
      T v = T(0.0);
      for (std::size_t k = 0; k < gamma.size(); ++k) v += gamma[k] * z(2 * k + static_cast<std::size_t>(c));
      return v;
    }));
  s.functions.push_back(automatic_function("Q2+P2", [gamma](const auto& z) {
    using T = typename std::decay_t<decltype(z)>::Scalar;
    T q = T(0.0), p = T(0.0);
    for (std::size_t k = 0; k < gamma.size(); ++k) {
      q += gamma[k] * z(2 * k);
      p += gamma[k] * z(2 * k + 1);
    }
    return T(q * q + p * p);
  }));
  // {I,Q} = 2P/…, {I,P}, {Q,P} = Σγ, {Q,Q²+P²} = 2P Σγ, {P,Q²+P²}: nonzero by design.
  s.non_involutive = {{1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 4}};
  s.sample = [n](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    Eigen::VectorXd z(2 * n);
    for (int k = 0; k < n; ++k) {  // a perturbed ring: vortices stay apart
      const double th = 2.0 * std::numbers::pi * k / n;
      z(2 * k) = std::cos(th) + u(rng);
      z(2 * k + 1) = std::sin(th) + u(rng);
    }
    return z;
  };
  return with_trajectory(std::move(s), 777, 0.01, 10.0,
                         "Aref, Phys. Fluids 22, 393 (1979): H, I, Q, P conserved; {Q,P} = sum gamma, so only H, I, Q^2+P^2 are in involution");
}

CheckedSystem magnets(int n, double trap) {
  if (n < 2 || n > 64) throw InvalidArgument("magnets: n = " + std::to_string(n) + "; must be in [2, 64]");
  if (!std::isfinite(trap) || trap < 0.0) throw InvalidArgument("magnets: trap = " + format_double(trap) + "; must be >= 0");
  hamiltonian::PointMagnets pm;
  pm.gamma.assign(static_cast<std::size_t>(n), 1.0);
  pm.space_dimension = 1;
  pm.trap = trap;
  CheckedSystem s;
  s.name = "magnets";
  s.description = "point-magnet chain (lib/hamiltonian), n = " + std::to_string(n) + ", gamma_k = 1, space dimension 1, trap = " +
                  format_double(trap) + "; state (x_1..x_n, y_1..y_n), bracket {x_k, y_k} = 1/gamma_k";
  s.dimension = 2 * n;
  s.structures.push_back(constant_structure("P0 weighted", weighted_matrix(pm.gamma, false)));
  Function h = hamiltonian_of(pm);
  h.gradient = [pm](const Eigen::VectorXd& z) {
    const int m = pm.n_particles();
    Eigen::VectorXd f(z.size());
    pm(z, f, 0.0);
    Eigen::VectorXd g(z.size());
    for (int k = 0; k < m; ++k) {
      const double gk = pm.gamma[static_cast<std::size_t>(k)];
      g(k) = -gk * f(m + k);     // ∂H/∂x_k = −γ_k ẏ_k
      g(m + k) = gk * f(k);      // ∂H/∂y_k = γ_k ẋ_k = γ_k y_k
    }
    return g;
  };
  s.functions.push_back(h);
  const auto gamma = pm.gamma;
  s.functions.push_back(automatic_function("M", [gamma](const auto& z) {
    using T = typename std::decay_t<decltype(z)>::Scalar;
    T v = T(0.0);
    const auto m = gamma.size();
    for (std::size_t k = 0; k < m; ++k) v += gamma[k] * z(static_cast<Eigen::Index>(m + k));
    return v;
  }));
  s.sample = [n](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.25, 0.25), up(-1.0, 1.0);
    Eigen::VectorXd z(2 * n);
    for (int k = 0; k < n; ++k) z(k) = k + u(rng);
    for (int k = 0; k < n; ++k) z(n + k) = up(rng);
    return z;
  };
  return with_trajectory(std::move(s), 4242, 0.005, 5.0,
                         "1/r magnets repel; no integrals beyond H and the momentum M are known for n >= 3 (none is claimed)");
}

}  // namespace tapdyn::bihamiltonian
