// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectrum of a flow: variational equations integrated with the flow and
/// Benettin QR re-orthonormalisation at a fixed interval.
#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/core/number.hpp"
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
  double sum_exponents = 0.0;      ///< Σλ_i over all d exponents (per unit time)
  double mean_divergence = 0.0;    ///< ⟨div f⟩ = ⟨tr J⟩ over the same intervals, integrated with the orbit
  double mismatch_standard_error = 0.0;  ///< standard error of Σλ − ⟨div f⟩ from the block means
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
/// Check: Σ ln|R_ii| over an interval is ln|det Φ| = ∫ tr J dt (Liouville), so Σλ must equal
/// ⟨div f⟩, integrated as one more component; when the tangent frame collapses inside an
/// interval (growth ratios beyond 1/ε) the small R_ii are lost and Σλ departs from it: status
/// not_converged ("tangent frame collapsed") when |Σλ − ⟨div f⟩| > 3 SE + 1e-6 (1 + |⟨div f⟩|).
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
    dy(d * (d + 1)) = j.trace();  // ∫ div f over the interval (reset at each QR)
  };
  Augmented y(d * (d + 1) + 1);
  y.head(d) = x0;
  Eigen::Map<Frame>(y.data() + d).setIdentity();
  y(d * (d + 1)) = 0.0;
  double div_sum = 0.0, mismatch_block = 0.0;
  std::vector<double> mismatch_means;
  const long long n_transient = static_cast<long long>(std::llround(o.transient / o.interval));
  const long long n_avg = std::max<long long>(o.blocks, std::llround(o.time / o.interval));
  const long long block_len = n_avg / o.blocks;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(d), block_sum = Eigen::VectorXd::Zero(d);
  long long in_block = 0;
  Eigen::HouseholderQR<Frame> qr;
  double t = 0.0;
  for (long long n = 0; n < n_transient + n_avg; ++n) {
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
    const double div_interval = y(d * (d + 1)) / o.interval;
    y(d * (d + 1)) = 0.0;
    if (n < n_transient) continue;
    double log_det = 0.0;
    for (int i = 0; i < d; ++i) {
      const double l = std::log(std::abs(diag(i))) / o.interval;
      sum(i) += l;
      block_sum(i) += l;
      log_det += l;
    }
    div_sum += div_interval;
    mismatch_block += log_det - div_interval;
    if (++in_block == block_len && static_cast<int>(r.block_means.size()) < o.blocks) {
      r.block_means.push_back(block_sum / static_cast<double>(block_len));
      mismatch_means.push_back(mismatch_block / static_cast<double>(block_len));
      block_sum.setZero();
      mismatch_block = 0.0;
      in_block = 0;
    }
  }
  const Eigen::VectorXd mean = sum / static_cast<double>(n_avg);
  r.exponents = mean.head(k);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(d);
  const double b = static_cast<double>(r.block_means.size());
  for (const auto& m : r.block_means) var += (m - mean).cwiseAbs2();
  r.standard_errors = (var / (b * (b - 1.0))).cwiseSqrt().head(k);
  r.sum_exponents = mean.sum();
  r.mean_divergence = div_sum / static_cast<double>(n_avg);
  double mismatch_var = 0.0;
  const double mismatch = r.sum_exponents - r.mean_divergence;
  for (double m : mismatch_means) mismatch_var += (m - mismatch) * (m - mismatch);
  r.mismatch_standard_error = std::sqrt(mismatch_var / (b * (b - 1.0)));
  if (!r.exponents.allFinite()) {
    r.status = Status::non_finite;
    r.message = "tangent frame degenerated (an exponent is not finite)";
    return r;
  }
  // In exact arithmetic the two agree interval by interval (Liouville); what is left is the
  // integration error of ln|det Φ| and of ∫ div f, both set by the integrator's tolerances: at the
  // defaults Lorenz gave Σλ − div f = 5.6e-7 on 13.67, 4e-8 relative (measured with the release
  // before this check, --time 100), so 1e-6 relative is 25 times that; plus 3 standard errors of
  // the block means. A collapsed frame misses by O(1) (Lorenz --interval 5: −5.68 against −13.67).
  const double allowed = 3.0 * r.mismatch_standard_error + 1e-6 * (1.0 + std::abs(r.mean_divergence));
  if (!(std::abs(mismatch) <= allowed)) {
    r.status = Status::not_converged;
    r.message = "tangent frame collapsed: sum of exponents " + format_double(r.sum_exponents) + " but <div f> = " +
                format_double(r.mean_divergence) + " (allowed difference " + format_double(allowed) +
                "); the growth over one QR interval exceeds what double precision holds: shorten --interval";
    return r;
  }
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::flows
