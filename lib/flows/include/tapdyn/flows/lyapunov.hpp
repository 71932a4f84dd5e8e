// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectrum of a flow: variational equations integrated with the flow and
/// Benettin QR re-orthonormalisation at a fixed interval.
#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/analysis/qr_spectrum.hpp"
#include "tapdyn/core/number.hpp"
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
  double sum_exponents = 0.0;      ///< Σλ_i over all d exponents (per unit time)
  double mean_divergence = 0.0;    ///< ⟨div f⟩ = ⟨tr J⟩ over the same intervals, integrated with the orbit
  double mismatch_standard_error = 0.0;  ///< standard error of Σλ − ⟨div f⟩ from the block means
  bool analytic_jacobian = true;             ///< false: central differences of the field
};

/// Lyapunov spectrum of the flow f from x0: the state and a d×d tangent frame Φ obey
/// ẋ = f(x, t), Φ̇ = J(x, t)Φ (J analytic if F has `jacobian`, else central differences),
/// integrated together over one `interval` as the tangent step of analysis::qr_spectrum
/// (Φ = QR, Householder) and λ_i = ⟨ln|R_ii|⟩/interval.
/// All d vectors are carried (so Σλ_i = ⟨div f⟩ holds when k = d) and the k largest are
/// reported. G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, Meccanica 15, 9 (1980);
/// A. Wolf, J. B. Swift, H. L. Swinney, J. A. Vastano, Physica D 16, 285 (1985).
/// Standard errors: standard deviation of block means / √blocks (blocks treated as
/// independent, which underestimates the error if blocks are shorter than the correlation time).
/// Check: Σ ln|R_ii| over an interval is ln|det Φ| = ∫ tr J dt (Liouville), so Σλ must equal
/// ⟨div f⟩, integrated as one more component; when the tangent frame collapses inside an
/// interval (growth ratios beyond 1/ε) the small R_ii are lost and Σλ departs from it: status
/// not_converged ("tangent frame collapsed") when |Σλ − ⟨div f⟩| > 3 SE + 1e4 tol (1 + |⟨div f⟩|),
/// tol the larger of the integrator's atol and rtol.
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
  y(d * (d + 1)) = 0.0;
  const long long n_transient = static_cast<long long>(std::llround(o.transient / o.interval));
  const long long n_avg = std::max<long long>(o.blocks, std::llround(o.time / o.interval));
  // ∫ div f over each averaged interval, in qr_spectrum's blocks (same block length and count).
  const long long block_len = n_avg / o.blocks;
  double div_sum = 0.0, div_block = 0.0;
  long long in_block = 0;
  std::vector<double> div_means;
  double t = 0.0;
  // The tangent step of a flow: one interval of the flow and its variational equations,
  // the frame carried in y after the state.
  Progress progress("lyapunov intervals", n_transient + n_avg);
  const auto step = [&](long long n, Frame& frame) {
    progress.advance();
    Eigen::Map<Frame>(y.data() + d) = frame;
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
      return r.status;
    }
    frame = Eigen::Map<const Frame>(y.data() + d);
    const double div_interval = y(d * (d + 1)) / o.interval;
    y(d * (d + 1)) = 0.0;
    if (n >= n_transient) {
      div_sum += div_interval;
      div_block += div_interval;
      if (++in_block == block_len && static_cast<long long>(div_means.size()) < o.blocks) {
        div_means.push_back(div_block / static_cast<double>(block_len));
        div_block = 0.0;
        in_block = 0;
      }
    }
    return Status::ok;
  };
  // Only |R_ii| enters the exponents, so Q may carry either sign convention. All d vectors are
  // carried; a vanishing R_ii shows as a non-finite exponent at the end.
  analysis::QrSpectrum s =
      analysis::qr_spectrum(Frame(Frame::Identity()), step, {n_transient, n_avg, o.blocks, o.interval, false});
  if (s.status != Status::ok) return r;
  r.exponents = s.exponents.head(k);
  r.standard_errors = s.standard_errors.head(k);
  r.sum_exponents = s.exponents.sum();
  r.mean_divergence = div_sum / static_cast<double>(n_avg);
  const double mismatch = r.sum_exponents - r.mean_divergence;
  double mismatch_var = 0.0;
  const double b = static_cast<double>(s.block_means.size());
  for (std::size_t i = 0; i < s.block_means.size() && i < div_means.size(); ++i) {
    const double m = s.block_means[i].sum() - div_means[i];
    mismatch_var += (m - mismatch) * (m - mismatch);
  }
  r.mismatch_standard_error = std::sqrt(mismatch_var / (b * (b - 1.0)));
  r.block_means = std::move(s.block_means);
  if (!r.exponents.allFinite()) {
    r.status = Status::non_finite;
    r.message = "tangent frame degenerated (an exponent is not finite)";
    return r;
  }
  // In exact arithmetic the two agree interval by interval (Liouville); what is left is the
  // integration error of ln|det Φ| and of ∫ div f, both set by the integrator's tolerances: at the
  // defaults (atol = rtol = 1e-10) Lorenz gave Σλ − div f = 5.6e-7 on 13.67, 4e-8 relative, i.e.
  // 400 tolerances (measured with the release before this check, --time 100); allowed: 1e4
  // tolerances relative (1e-6 at the defaults, 25 times the measured), plus 3 standard errors of
  // the block means. A collapsed frame misses by O(1) (Lorenz --interval 5: −5.68 against −13.67).
  const double tolerance = std::max(o.integrator.atol, o.integrator.rtol);
  const double allowed = 3.0 * r.mismatch_standard_error + 1e4 * tolerance * (1.0 + std::abs(r.mean_divergence));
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
