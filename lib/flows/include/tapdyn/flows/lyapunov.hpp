// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectrum of a flow: variational equations integrated with the flow and
/// Benettin QR re-orthonormalisation at a fixed interval.
#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/flows/integrate.hpp"

namespace tapdyn::flows {

/// Options of `flow_lyapunov_spectrum`.
struct FlowLyapunovOptions {
  IntegratorOptions integrator{};  ///< integrator of the combined flow + variational system
  double time = 1e4;        ///< averaging time (time units, > 0)
  double transient = 100;   ///< time before averaging; aligns the tangent frame (>= 0)
  double interval = 1.0;    ///< time between QR re-orthonormalisations (> 0); short enough
                            ///< that ‖δx‖ grows by far less than 1/ε between them
  int exponents = 0;        ///< number k of leading exponents reported (0: all d)
  int blocks = 20;          ///< blocks for the standard error (>= 2)
  double escape_radius = 1e8;  ///< escape when max|x_i| exceeds this (state units)
};
void validate(const FlowLyapunovOptions& o, int dimension);
template <class V>
void visit_fields(FlowLyapunovOptions& o, V&& v) {
  visit_fields(o.integrator, v);
  v("time", o.time, "averaging time");
  v("transient", o.transient, "time before averaging starts");
  v("interval", o.interval, "time between QR re-orthonormalisations");
  v("exponents", o.exponents, "number of leading exponents (0: all)");
  v("blocks", o.blocks, "blocks for the standard error of each exponent");
  v("escape_radius", o.escape_radius, "orbit escapes when max |x_i| exceeds this");
}

/// Lyapunov exponents of a flow (per unit time) with their convergence estimate.
struct FlowLyapunovResult {
  Status status = Status::not_run;
  std::string message;
  Eigen::VectorXd exponents;        ///< λ_1 >= … >= λ_k (per unit time, natural log)
  Eigen::VectorXd standard_errors;  ///< standard error of each λ_i from the block means
  std::vector<Eigen::VectorXd> block_means;  ///< λ estimate of each block, in order
  long long reorthonormalisations = 0;       ///< QR steps performed (transient included)
  bool analytic_jacobian = true;             ///< false: central differences of the field
};

/// Lyapunov spectrum of the flow f from x0: the state and a d×d tangent frame Φ obey
/// ẋ = f(x, t), Φ̇ = J(x, t)Φ (J analytic if F has `jacobian`, else central differences),
/// integrated together; every `interval` Φ = QR (Householder) and λ_i = ⟨ln|R_ii|⟩/interval.
/// All d vectors are carried (so Σλ_i = ⟨div f⟩ holds when k = d) and the k largest are
/// reported. G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, Meccanica 15, 9 (1980);
/// A. Wolf, J. B. Swift, H. L. Swinney, J. A. Vastano, Physica D 16, 285 (1985).
/// Standard errors: standard deviation of block means / √blocks (blocks treated as
/// independent, which underestimates the error if blocks are shorter than the correlation time).
template <vector_field F>
FlowLyapunovResult flow_lyapunov_spectrum(const F& f, const state_t<F>& x0, const FlowLyapunovOptions& o = {}) {
  constexpr int d = dimension_v<F>;
  using State = state_t<F>;
  using Frame = Eigen::Matrix<double, d, d>;
  using Augmented = Eigen::VectorXd;  // (x, Φ column-major): see detail::Vec
  validate(o, d);
  FlowLyapunovResult r;
  r.analytic_jacobian = has_flow_jacobian<F>;
  const int k = o.exponents == 0 ? d : o.exponents;
  const auto variational = [&f](const Augmented& y, Augmented& dy, double t) {
    const State x = y.head(d);
    State fx;
    f(x, fx, t);
    dy.head(d) = fx;
    const jacobian_t<F> j = flow_jacobian(f, x, t);
    const Eigen::Map<const Frame> phi(y.data() + d);
    Eigen::Map<Frame> dphi(dy.data() + d);
    dphi.noalias() = j * phi;
  };
  Augmented y(d * (d + 1));
  y.head(d) = x0;
  Eigen::Map<Frame>(y.data() + d).setIdentity();
  const long long n_transient = static_cast<long long>(std::llround(o.transient / o.interval));
  const long long n_avg = std::max<long long>(o.blocks, std::llround(o.time / o.interval));
  const long long block_len = n_avg / o.blocks;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(d), block_sum = Eigen::VectorXd::Zero(d);
  long long in_block = 0;
  Eigen::HouseholderQR<Frame> qr;
  double t = 0.0;
  Progress progress("lyapunov intervals", n_transient + n_avg);
  for (long long n = 0; n < n_transient + n_avg; ++n) {
    progress.advance();
    // The guard stops inside the interval when the orbit escapes (a solution blowing up in
    // finite time never reaches the interval's end).
    const auto stop = detail::integrate_dynamic(variational, y, t, t + o.interval, o.integrator, [&](const Augmented& v) {
      return v.head(d).cwiseAbs().maxCoeff() > o.escape_radius;
    });
    t += o.interval;
    ++r.reorthonormalisations;
    if (stop != detail::IntegrationStop::reached || !y.allFinite() || y.head(d).cwiseAbs().maxCoeff() > o.escape_radius) {
      r.status = stop == detail::IntegrationStop::stalled ? Status::not_converged
                 : (y.allFinite() && stop != detail::IntegrationStop::non_finite) ? Status::escaped
                                                                                 : Status::non_finite;
      r.message = std::string(r.status == Status::escaped        ? "orbit escaped"
                              : r.status == Status::not_converged ? "the integrator step underflowed (no progress in time)"
                                                                  : "state became non-finite") +
                  " in the interval ending at t = " + std::to_string(t);
      return r;
    }
    Eigen::Map<Frame> phi(y.data() + d);
    qr.compute(phi);
    const Frame q = qr.householderQ();
    // Only |R_ii| enters the exponents, so Q may carry either sign convention.
    Eigen::Matrix<double, d, 1> diag = qr.matrixQR().diagonal();
    phi = q;
    if (n < n_transient) continue;
    for (int i = 0; i < d; ++i) {
      const double l = std::log(std::abs(diag(i))) / o.interval;
      sum(i) += l;
      block_sum(i) += l;
    }
    if (++in_block == block_len && static_cast<int>(r.block_means.size()) < o.blocks) {
      r.block_means.push_back(block_sum / static_cast<double>(block_len));
      block_sum.setZero();
      in_block = 0;
    }
  }
  const Eigen::VectorXd mean = sum / static_cast<double>(n_avg);
  r.exponents = mean.head(k);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(d);
  const double b = static_cast<double>(r.block_means.size());
  for (const auto& m : r.block_means) var += (m - mean).cwiseAbs2();
  r.standard_errors = (var / (b * (b - 1.0))).cwiseSqrt().head(k);
  if (!r.exponents.allFinite()) {
    r.status = Status::non_finite;
    r.message = "tangent frame degenerated (an exponent is not finite)";
    return r;
  }
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::flows
