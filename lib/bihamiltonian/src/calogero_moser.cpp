// SPDX-License-Identifier: MIT
// Rational Calogero–Moser system with its Hermitian Lax matrix (Moser 1975).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <random>

#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bihamiltonian {

namespace {
using Cplx = std::complex<double>;

Eigen::MatrixXcd cm_lax(int n, double g, const Eigen::VectorXd& x) {
  Eigen::MatrixXcd l = Eigen::MatrixXcd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    l(j, j) = x(n + j);
    for (int k = 0; k < n; ++k)
      if (k != j) l(j, k) = Cplx(0.0, g / (x(j) - x(k)));
  }
  return l;
}

// I_k = tr L^k / k. ∂/∂p_m = (L^{k−1})_mm; ∂/∂q_m = Σ_{j,k} (L^{k−1})_{kj} ∂L_{jk}/∂q_m with
// ∂L_{jk}/∂q_m = −i g (δ_jm − δ_km)/(q_j − q_k)². L is Hermitian, so these are real.
Function cm_trace(int n, double g, int k) {
  Function f;
  f.name = "I" + std::to_string(k);
  f.source = DerivativeSource::analytic;
  f.value = [n, g, k](const Eigen::VectorXd& x) {
    const Eigen::MatrixXcd l = cm_lax(n, g, x);
    Eigen::MatrixXcd p = Eigen::MatrixXcd::Identity(n, n);
    for (int j = 0; j < k; ++j) p = p * l;
    return p.trace().real() / k;
  };
  f.gradient = [n, g, k](const Eigen::VectorXd& x) {
    const Eigen::MatrixXcd l = cm_lax(n, g, x);
    Eigen::MatrixXcd p = Eigen::MatrixXcd::Identity(n, n);
    for (int j = 0; j + 1 < k; ++j) p = p * l;
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(2 * n);
    for (int m = 0; m < n; ++m) {
      grad(n + m) = p(m, m).real();
      Cplx s = 0.0;
      for (int j = 0; j < n; ++j) {
        if (j == m) continue;
        const double d = x(m) - x(j);
        const Cplx dl = Cplx(0.0, -g / (d * d));  // ∂L_{mj}/∂q_m; ∂L_{jm}/∂q_m = −dl
        s += p(j, m) * dl - p(m, j) * dl;
      }
      grad(m) = s.real();
    }
    return grad;
  };
  f.magnitude = [n, g, k](const Eigen::VectorXd& x) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(cm_lax(n, g, x), Eigen::EigenvaluesOnly);
    return es.eigenvalues().cwiseAbs().array().pow(k).sum() / k;
  };
  return f;
}
}  // namespace

CheckedSystem calogero_moser(int n, double g) {
  if (n < 2 || n > 40) throw InvalidArgument("calogero-moser: n = " + std::to_string(n) + "; must be in [2, 40]");
  if (!std::isfinite(g) || g == 0.0) throw InvalidArgument("calogero-moser: coupling = " + format_double(g) + "; must be finite and nonzero");
  CheckedSystem s;
  s.name = "calogero-moser";
  s.description = "rational Calogero-Moser, n = " + std::to_string(n) + " particles, g = " + format_double(g) +
                  ", canonical (q, p), dimensionless";
  s.dimension = 2 * n;
  s.structures.push_back(constant_structure("P0 canonical", canonical_matrix(n)));
  for (int k = 1; k <= n; ++k) s.functions.push_back(cm_trace(n, g, k));
  s.sample = [n](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uq(-0.3, 0.3), up(-1.0, 1.0);
    Eigen::VectorXd x(2 * n);
    for (int i = 0; i < n; ++i) x(i) = i + uq(rng);  // separation ≥ 0.4: L stays moderate
    for (int i = 0; i < n; ++i) x(n + i) = up(rng);
    return x;
  };
  // Start: particles one unit apart with momenta cos(i + 1); the repulsion spreads them out.
  s.initial = Eigen::VectorXd(2 * n);
  for (int i = 0; i < n; ++i) {
    s.initial(i) = i;
    s.initial(n + i) = 0.5 * std::cos(i + 1.0);
  }
  s.flow_function = 1;  // I_2 = H
  s.dt = 0.01;
  s.duration = 10.0;
  s.notes = {"Calogero, J. Math. Phys. 12, 419 (1971); Moser, Adv. Math. 16, 197 (1975)",
             "canonical bracket only: the second (quadratic) structure of the rational CM system is not built"};
  return s;
}

}  // namespace tapdyn::bihamiltonian
