// SPDX-License-Identifier: MIT
#pragma once
/// Built-in initial configurations and TOML case files.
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

/// A TOML case file (docs/hamiltonian.md, data/cases/): top-level keys `system`, `scheme`,
/// `dt`, `steps`, optional `kirchhoff_units`, `omega0`, `radius`, `trap`, `space_dimension`,
/// and the particles as arrays `gamma = [...]`, `x = [...]` (N·n values), `y = [...]`
/// (vortices: y coordinates; magnets: velocities, default 0), or `config = "ngon:5"`.
struct CaseFile {
  std::string system;       ///< "vortices", "magnets", "bec" (empty: not given)
  std::string scheme;       ///< empty: not given
  double dt = 0.0;          ///< 0: not given
  long long steps = 0;      ///< 0: not given
  bool kirchhoff_units = false;
  double omega0 = 1.0;
  double radius = 1.0;
  double trap = 0.0;
  int space_dimension = 1;
  std::string config;       ///< built-in configuration, if any
  std::vector<double> gamma, x, y;
};
/// Reads a case file; throws IoError if unreadable, InvalidArgument naming the file, line and key otherwise.
CaseFile read_case_file(const std::string& path);

}  // namespace tapdyn::hamiltonian
