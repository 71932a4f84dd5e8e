// SPDX-License-Identifier: MIT
#include "tapdyn/analysis/periodic.hpp"

#include <algorithm>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::analysis {

std::string_view to_string(Stability s) {
  switch (s) {
    case Stability::sink: return "sink";
    case Stability::source: return "source";
    case Stability::saddle: return "saddle";
    case Stability::neutral: return "neutral";
  }
  return "unknown";
}

void validate(const PeriodicOptions& o) {
  if (o.period < 1) throw InvalidArgument("PeriodicOptions::period = " + std::to_string(o.period) + "; must be >= 1");
  if (o.max_iterations < 1)
    throw InvalidArgument("PeriodicOptions::max_iterations = " + std::to_string(o.max_iterations) + "; must be >= 1");
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
    throw InvalidArgument("PeriodicOptions::tolerance = " + format_double(o.tolerance) + "; must be finite and > 0");
  if (!(o.unit_circle_tol > 0) || !std::isfinite(o.unit_circle_tol))
    throw InvalidArgument("PeriodicOptions::unit_circle_tol = " + format_double(o.unit_circle_tol) + "; must be > 0");
}

Stability classify(const Eigen::VectorXcd& mu, double tol) {
  int inside = 0, outside = 0, on = 0;
  for (int i = 0; i < mu.size(); ++i) {
    const double a = std::abs(mu(i));
    if (std::abs(a - 1.0) <= tol) ++on;
    else if (a < 1.0) ++inside;
    else ++outside;
  }
  if (on > 0) return Stability::neutral;
  if (outside == 0) return Stability::sink;
  if (inside == 0) return Stability::source;
  return Stability::saddle;
}

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& m) {
  Eigen::VectorXcd ev;
  if (m.rows() == 1) {
    ev = Eigen::VectorXcd::Constant(1, std::complex<double>(m(0, 0), 0.0));
  } else {
    ev = Eigen::EigenSolver<Eigen::MatrixXd>(m, false).eigenvalues();
  }
  std::vector<std::complex<double>> v(ev.data(), ev.data() + ev.size());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return std::arg(a) > std::arg(b);
  });
  for (std::size_t i = 0; i < v.size(); ++i) ev(static_cast<Eigen::Index>(i)) = v[i];
  return ev;
}

}  // namespace tapdyn::analysis
