// SPDX-License-Identifier: MIT
// Open Toda lattice in Flaschka variables: the linear and quadratic brackets (Damianou 1994).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"

namespace tapdyn::bihamiltonian {

namespace {
// x = (a_0 … a_{n−2}, b_0 … b_{n−1}); indices of a_i and b_i in x.
struct TodaIndex {
  int n;
  int a(int i) const { return i; }
  int b(int i) const { return n - 1 + i; }
};

template <class T>
void set_pair(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m, int i, int j, const T& v) {
  m(i, j) = v;
  m(j, i) = -v;
}

/// The matrix of a bracket of the n-site lattice at x (scalar type of x, so that AD types pass
/// through): zero, then `fill(m, index)` sets its antisymmetric pairs.
template <class V, class Fill>
auto bracket_matrix(int n, const V& x, Fill&& fill) {
  using T = typename V::Scalar;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> m =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(x.size(), x.size());
  fill(m, TodaIndex{n});
  return m;
}

struct Linear {
  int n;
  template <class V>
  auto operator()(const V& x) const {
    return bracket_matrix(n, x, [&](auto& m, const TodaIndex& ix) {
      using T = typename V::Scalar;
      for (int i = 0; i + 1 < n; ++i) {
        set_pair<T>(m, ix.a(i), ix.b(i), T(-x(ix.a(i))));
        set_pair<T>(m, ix.a(i), ix.b(i + 1), T(x(ix.a(i))));
      }
    });
  }
};

struct Quadratic {
  int n;
  double half;
  template <class V>
  auto operator()(const V& x) const {
    return bracket_matrix(n, x, [&](auto& m, const TodaIndex& ix) {
      using T = typename V::Scalar;
      for (int i = 0; i + 1 < n; ++i) {
        const T ai = x(ix.a(i));
        if (i + 2 < n) set_pair<T>(m, ix.a(i), ix.a(i + 1), T(half * ai * x(ix.a(i + 1))));
        set_pair<T>(m, ix.a(i), ix.b(i), T(-ai * x(ix.b(i))));
        set_pair<T>(m, ix.a(i), ix.b(i + 1), T(ai * x(ix.b(i + 1))));
        set_pair<T>(m, ix.b(i), ix.b(i + 1), T(2.0 * ai * ai));
      }
    });
  }
};

Eigen::MatrixXd lax(int n, const Eigen::VectorXd& x) {
  const TodaIndex ix{n};
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) l(i, i) = x(ix.b(i));
  for (int i = 0; i + 1 < n; ++i) l(i, i + 1) = l(i + 1, i) = x(ix.a(i));
  return l;
}

// H_k = tr L^k / k; ∂H_k/∂b_i = (L^{k−1})_ii, ∂H_k/∂a_i = 2 (L^{k−1})_{i,i+1} (L symmetric).
Function trace_power(int n, int k) {
  Function f;
  f.name = "H" + std::to_string(k);
  f.source = DerivativeSource::analytic;
  f.value = [n, k](const Eigen::VectorXd& x) {
    const Eigen::MatrixXd l = lax(n, x);
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(n, n);
    for (int j = 0; j < k; ++j) p = p * l;
    return p.trace() / k;
  };
  f.gradient = [n, k](const Eigen::VectorXd& x) {
    const TodaIndex ix{n};
    const Eigen::MatrixXd l = lax(n, x);
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(n, n);
    for (int j = 0; j + 1 < k; ++j) p = p * l;
    Eigen::VectorXd g(x.size());
    for (int i = 0; i < n; ++i) g(ix.b(i)) = p(i, i);
    for (int i = 0; i + 1 < n; ++i) g(ix.a(i)) = 2.0 * p(i, i + 1);
    return g;
  };
  // Σ|λ_i|^k / k: the size of the terms of tr L^k in the eigenbasis.
  f.magnitude = [n, k](const Eigen::VectorXd& x) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(lax(n, x), Eigen::EigenvaluesOnly);
    return es.eigenvalues().cwiseAbs().array().pow(k).sum() / k;
  };
  return f;
}
}  // namespace

CheckedSystem toda(int n, double quadratic_half) {
  if (n < 2 || n > 40) throw InvalidArgument("toda: n = " + std::to_string(n) + "; must be in [2, 40]");
  CheckedSystem s;
  s.name = "toda";
  s.description = "open Toda lattice, n = " + std::to_string(n) +
                  " sites, Flaschka variables (a_1..a_{n-1}, b_1..b_n), dimensionless";
  s.dimension = 2 * n - 1;
  s.structures.push_back(automatic_structure("P0 linear", s.dimension, Linear{n}));
  s.structures.push_back(automatic_structure("P1 quadratic", s.dimension, Quadratic{n, quadratic_half}));
  for (int k = 1; k <= n; ++k) s.functions.push_back(trace_power(n, k));
  s.lenard = true;
  const int dim = s.dimension;
  s.sample = [n, dim](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ua(0.3, 1.2), ub(-1.0, 1.0);
    Eigen::VectorXd x(dim);
    for (int i = 0; i + 1 < n; ++i) x(i) = ua(rng);
    for (int i = 0; i < n; ++i) x(n - 1 + i) = ub(rng);
    return x;
  };
  // Start: q_i = 0 (so a_i = ½), momenta p_i = sin(i + 1) (b_i = −½ p_i), a generic point.
  s.initial = Eigen::VectorXd(dim);
  for (int i = 0; i + 1 < n; ++i) s.initial(i) = 0.5;
  for (int i = 0; i < n; ++i) s.initial(n - 1 + i) = -0.5 * std::sin(i + 1.0);
  s.flow_structure = 0;
  s.flow_function = 1;  // H2: ȧ = a(b_{i+1} − b_i), ḃ = 2(a_i² − a_{i−1}²)
  s.dt = 0.01;
  s.duration = 10.0;
  s.notes = {"Flaschka, Phys. Rev. B 9, 1924 (1974); Damianou, J. Math. Phys. 35, 5511 (1994)",
             "P0, P1 derivatives by forward-mode AD (Eigen AutoDiffScalar); H_k gradients analytic"};
  if (quadratic_half != 0.5) s.notes.push_back("negative control: {a_i,a_{i+1}} coefficient " + std::to_string(quadratic_half));
  return s;
}

}  // namespace tapdyn::bihamiltonian
