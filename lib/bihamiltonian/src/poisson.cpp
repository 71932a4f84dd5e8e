// SPDX-License-Identifier: MIT
#include "tapdyn/bihamiltonian/poisson.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tapdyn::bihamiltonian {

std::string to_string(DerivativeSource s) {
  switch (s) {
    case DerivativeSource::analytic: return "analytic";
    case DerivativeSource::automatic: return "automatic";
    case DerivativeSource::finite_difference: return "finite-difference";
  }
  return "?";
}

namespace {
// Central-difference step h = ∛ε·max(1, |x|): balances truncation O(h²) and round-off O(ε/h).
double fd_step(double x) { return std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x)); }
}  // namespace

std::vector<Eigen::MatrixXd> derivatives(const PoissonStructure& p, const Eigen::VectorXd& x) {
  const auto n = static_cast<std::size_t>(x.size());
  if (p.constant) {
    const Eigen::MatrixXd m = p.matrix(x);
    return std::vector<Eigen::MatrixXd>(n, Eigen::MatrixXd::Zero(m.rows(), m.cols()));
  }
  if (p.derivatives) return p.derivatives(x);
  std::vector<Eigen::MatrixXd> d;
  d.reserve(n);
  Eigen::VectorXd y = x;
  for (Eigen::Index l = 0; l < x.size(); ++l) {
    const double h = fd_step(x(l));
    y(l) = x(l) + h;
    const Eigen::MatrixXd plus = p.matrix(y);
    y(l) = x(l) - h;
    const Eigen::MatrixXd minus = p.matrix(y);
    y(l) = x(l);
    d.emplace_back((plus - minus) / (2.0 * h));
  }
  return d;
}

Eigen::VectorXd gradient(const Function& f, const Eigen::VectorXd& x) {
  if (f.gradient) return f.gradient(x);
  Eigen::VectorXd g(x.size());
  Eigen::VectorXd y = x;
  for (Eigen::Index l = 0; l < x.size(); ++l) {
    const double h = fd_step(x(l));
    y(l) = x(l) + h;
    const double plus = f.value(y);
    y(l) = x(l) - h;
    const double minus = f.value(y);
    y(l) = x(l);
    g(l) = (plus - minus) / (2.0 * h);
  }
  return g;
}

double magnitude(const Function& f, const Eigen::VectorXd& x) {
  return f.magnitude ? f.magnitude(x) : std::abs(f.value(x));
}

PoissonStructure pencil(const PoissonStructure& p0, double lambda, const PoissonStructure& p1) {
  PoissonStructure p;
  p.name = p0.name + " + " + std::to_string(lambda) + " " + p1.name;
  p.dimension = p0.dimension;
  p.constant = p0.constant && p1.constant;
  // The pencil's derivatives are as good as the worse of its parts.
  p.source = std::max(p0.source, p1.source);
  p.matrix = [p0, p1, lambda](const Eigen::VectorXd& x) -> Eigen::MatrixXd {
    return p0.matrix(x) + lambda * p1.matrix(x);
  };
  p.derivatives = [p0, p1, lambda](const Eigen::VectorXd& x) {
    auto d0 = derivatives(p0, x);
    const auto d1 = derivatives(p1, x);
    for (std::size_t l = 0; l < d0.size(); ++l) d0[l] += lambda * d1[l];
    return d0;
  };
  return p;
}

PoissonStructure constant_structure(std::string name, Eigen::MatrixXd m) {
  PoissonStructure p;
  p.name = std::move(name);
  p.dimension = static_cast<int>(m.rows());
  p.constant = true;
  p.source = DerivativeSource::analytic;
  p.matrix = [m = std::move(m)](const Eigen::VectorXd&) { return m; };
  return p;
}

Eigen::MatrixXd canonical_matrix(int m) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  j.topRightCorner(m, m).setIdentity();
  j.bottomLeftCorner(m, m) = -Eigen::MatrixXd::Identity(m, m);
  return j;
}

}  // namespace tapdyn::bihamiltonian
