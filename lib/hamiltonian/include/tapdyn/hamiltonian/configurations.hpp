// SPDX-License-Identifier: MIT
#pragma once
/// Built-in initial configurations (case files: case.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace tapdyn::hamiltonian {

/// Positions and strengths of N particles in the plane (vortex state layout x1, y1, …).
struct Configuration {
  std::vector<double> gamma;  ///< strengths
  Eigen::VectorXd z;          ///< (x_1, y_1, …, x_N, y_N)
};

/// Regular N-gon of equal vortices γ on the circle of radius R, vertex 0 at angle `phase`.
/// Thomson (1883): rotates rigidly at Ω = c (N − 1) γ / (2R²).
Configuration ngon(int n, double radius = 1.0, double gamma = 1.0, double phase = 0.0);

/// Aref's self-similar collapsing triple: γ = (2, 2, −1) at z = (−1, 1, 1 + i√2); in seed
/// units it collapses at τ = 3/√2. H. Aref, Phys. Fluids 22, 393 (1979); Novikov & Sedov (1979).
Configuration collapsing_triple();

/// N vortices uniformly in the disc of radius R with γ_k = ±1 alternating (so the
/// configuration has no drift), drawn from mt19937_64 seeded with `seed` and re-drawn until
/// every pair is at least 0.05 R apart. Same seed, same configuration (same library build).
Configuration random_vortices(int n, std::uint64_t seed, double radius = 1.0);

/// Parses "ngon:N", "random:N" (seed from `seed`) or "collapse"; throws InvalidArgument.
Configuration builtin_configuration(const std::string& spec, std::uint64_t seed);

}  // namespace tapdyn::hamiltonian
