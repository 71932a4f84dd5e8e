// SPDX-License-Identifier: MIT
#pragma once
/// Poisson structures and Hamiltonian functions on a finite-dimensional phase space R^n:
/// a state-dependent skew matrix P(x) (the bracket {f, g}(x) = ∇f(x)ᵀ P(x) ∇g(x)) with its
/// first derivatives ∂P/∂x_l, and functions H(x) with gradients. Derivatives come from an
/// analytic formula where the system gives one, otherwise from forward-mode automatic
/// differentiation (Eigen's AutoDiffScalar: exact to round-off), and central finite
/// differences only as a last resort; each object records which (DerivativeSource).
/// Theory and conventions: docs/bihamiltonian.md. See also: checks.hpp.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <utility>
#include <vector>

namespace tapdyn::bihamiltonian {

/// Where derivatives come from.
enum class DerivativeSource { analytic, automatic, finite_difference };
std::string to_string(DerivativeSource s);

/// The AD scalar: value and gradient with respect to all n coordinates.
using Dual = Eigen::AutoDiffScalar<Eigen::VectorXd>;
using DualVector = Eigen::Matrix<Dual, Eigen::Dynamic, 1>;
using DualMatrix = Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic>;

/// A Poisson structure candidate P(x) (n × n) and its derivatives. Whether it is Poisson
/// (skew, Jacobi) is what checks.hpp tests; nothing here assumes it.
struct PoissonStructure {
  std::string name;  ///< short label used in reports, e.g. "P0 (linear)"
  int dimension = 0;  ///< n
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> matrix;  ///< x ↦ P(x)
  /// x ↦ (∂P/∂x_0, …, ∂P/∂x_{n−1}); empty: central finite differences of `matrix`.
  std::function<std::vector<Eigen::MatrixXd>(const Eigen::VectorXd&)> derivatives;
  DerivativeSource source = DerivativeSource::finite_difference;
  bool constant = false;  ///< P does not depend on x (every ∂P/∂x_l = 0)
};

/// ∂P/∂x_l for l = 0 … n−1 from `p.derivatives`, or by central differences with
/// h_l = ∛ε·max(1, |x_l|) (error O(h²) ≈ ε^{2/3} relative) when it has none.
std::vector<Eigen::MatrixXd> derivatives(const PoissonStructure& p, const Eigen::VectorXd& x);

/// A phase-space function with its gradient (a Hamiltonian or a candidate invariant).
struct Function {
  std::string name;  ///< e.g. "H2 = tr L^2/2"
  std::function<double(const Eigen::VectorXd&)> value;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> gradient;  ///< empty: central differences
  /// Size of the terms that make up H(x) (e.g. Σ|λ_i|^k/k for tr L^k/k), so conservation
  /// errors are relative to what the sum is made of, not to a value that may cancel to 0.
  /// Empty: |H(x)|.
  std::function<double(const Eigen::VectorXd&)> magnitude;
  DerivativeSource source = DerivativeSource::finite_difference;
};

Eigen::VectorXd gradient(const Function& f, const Eigen::VectorXd& x);
double magnitude(const Function& f, const Eigen::VectorXd& x);

/// P0 + λ·P1 (for the compatibility check); derivatives combine the same way.
PoissonStructure pencil(const PoissonStructure& p0, double lambda, const PoissonStructure& p1);

/// A constant structure (canonical, weighted canonical, ∂x on a grid).
PoissonStructure constant_structure(std::string name, Eigen::MatrixXd p);

/// The canonical structure J = [[0, I], [−I, 0]] on (q_1 … q_m, p_1 … p_m), n = 2m.
Eigen::MatrixXd canonical_matrix(int m);

namespace detail {
inline DualVector seed(const Eigen::VectorXd& x) {
  const auto n = x.size();
  DualVector d(n);
  for (Eigen::Index i = 0; i < n; ++i) d(i) = Dual(x(i), static_cast<int>(n), static_cast<int>(i));
  return d;
}
}  // namespace detail

/// A Poisson structure from a generic callable `f(const DualVector&) -> DualMatrix` (written
/// once as a template on the scalar, called with double for P and with Dual for ∂P):
/// forward-mode AD, one pass giving all n derivatives of every entry.
template <class F>
PoissonStructure automatic_structure(std::string name, int n, F f) {
  PoissonStructure p;
  p.name = std::move(name);
  p.dimension = n;
  p.source = DerivativeSource::automatic;
  p.matrix = [f](const Eigen::VectorXd& x) -> Eigen::MatrixXd { return f(x); };
  p.derivatives = [f, n](const Eigen::VectorXd& x) {
    const DualMatrix m = f(detail::seed(x));
    std::vector<Eigen::MatrixXd> d(static_cast<std::size_t>(n), Eigen::MatrixXd::Zero(m.rows(), m.cols()));
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const auto& g = m(i, j).derivatives();
        if (g.size() == 0) continue;  // a constant entry carries no derivative vector
        for (int l = 0; l < n; ++l) d[static_cast<std::size_t>(l)](i, j) = g(l);
      }
    return d;
  };
  return p;
}

/// A function from a generic callable `f(const DualVector&) -> Dual` (template on the scalar):
/// value with double, gradient by forward-mode AD.
template <class F>
Function automatic_function(std::string name, F f) {
  Function h;
  h.name = std::move(name);
  h.source = DerivativeSource::automatic;
  h.value = [f](const Eigen::VectorXd& x) { return static_cast<double>(f(x)); };
  h.gradient = [f](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    const Dual v = f(detail::seed(x));
    if (v.derivatives().size() == 0) return Eigen::VectorXd::Zero(x.size());
    return v.derivatives();
  };
  return h;
}

}  // namespace tapdyn::bihamiltonian
