// SPDX-License-Identifier: MIT
#pragma once
// Helpers for the Hamiltonian tests: fixed-step runs, the closed-form collapse, FD step Jacobians.
#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "tapdyn/hamiltonian/configurations.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

namespace tapdyn::testing {

template <class Sys, class Stepper>
Eigen::VectorXd run_steps(const Sys& s, Stepper& st, Eigen::VectorXd z, double dt, long long n) {
  for (long long i = 0; i < n; ++i) st.do_step(s, z, static_cast<double>(i) * dt, dt);
  return z;
}

/// Aref's collapsing triple: ż_k(0) = λ (z_k(0) − Z) and z_k(t) = Z + (z_k(0) − Z)(1 − t/τ)^{−λτ}.
struct CollapseSolution {
  hamiltonian::PointVortices sys;
  Eigen::VectorXd z0;
  std::complex<double> centre, lambda;
  double tau = 0.0;
  CollapseSolution() {
    const auto c = hamiltonian::collapsing_triple();
    sys.gamma = c.gamma;
    z0 = c.z;
    const auto ctr = hamiltonian::centre_of_vorticity(sys, z0);
    centre = {ctr[0], ctr[1]};
    Eigen::VectorXd v;
    sys(z0, v, 0.0);
    lambda = std::complex<double>(v(0), v(1)) / (std::complex<double>(z0(0), z0(1)) - centre);
    tau = -1.0 / (2.0 * lambda.real());
  }
  Eigen::VectorXd at(double t) const {
    Eigen::VectorXd z(6);
    const std::complex<double> f = std::exp(-lambda * tau * std::log(1.0 - t / tau));
    for (int k = 0; k < 3; ++k) {
      const std::complex<double> w = centre + (std::complex<double>(z0(2 * k), z0(2 * k + 1)) - centre) * f;
      z(2 * k) = w.real();
      z(2 * k + 1) = w.imag();
    }
    return z;
  }
};

/// Central-difference Jacobian of one step z ↦ Φ_h(z); δ = 1e-5 balances the O(δ²)
/// truncation (~1e-10 here) against round-off ε/δ (~1e-11).
template <class Sys, class MakeStepper>
Eigen::MatrixXd step_jacobian(const Sys& s, MakeStepper make, const Eigen::VectorXd& z, double dt) {
  const double d = 1e-5;
  const auto n = z.size();
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp(i) += d;
    zm(i) -= d;
    auto a = make();
    auto b = make();
    a.do_step(s, zp, 0.0, dt);
    b.do_step(s, zm, 0.0, dt);
    m.col(i) = (zp - zm) / (2.0 * d);
  }
  return m;
}

/// A four-vortex configuration with distinct strengths and no symmetry (chaotic-looking
/// but bounded: Σγ > 0 and well separated).
inline hamiltonian::Configuration four_vortices() {
  hamiltonian::Configuration c;
  c.gamma = {1.0, 0.7, -0.4, 1.3};
  c.z.resize(8);
  c.z << 1.0, 0.1, -0.6, 0.8, -0.3, -0.9, 0.4, -0.2;
  return c;
}

}  // namespace tapdyn::testing
