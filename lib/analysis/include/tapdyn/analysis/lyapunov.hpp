// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectrum of a map by QR re-orthonormalisation of the tangent map.
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/analysis/qr_spectrum.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/jacobian.hpp"
#include "tapdyn/core/progress.hpp"

namespace tapdyn::analysis {

/// Options of `lyapunov_spectrum`.
struct LyapunovOptions {
  long long iterations = 100000;  ///< iterations averaged over (>= blocks)
  long long transient = 1000;     ///< iterations before averaging; aligns the tangent frame (>= 0)
  int exponents = 0;              ///< number k of leading exponents (0: all d)
  int blocks = 20;                ///< blocks for the standard error (>= 2)
  double escape_radius = 1e8;     ///< escape when max|x_i| exceeds this (state units)
};
void validate(const LyapunovOptions& o, int dimension);

template <class V>
void visit_fields(LyapunovOptions& o, V&& v) {
  v("iterations", o.iterations, "iterations averaged over");
  v("transient", o.transient, "iterations before averaging starts");
  v("exponents", o.exponents, "number of leading exponents (0: all)");
  v("blocks", o.blocks, "blocks for the standard error of each exponent");
  v("escape_radius", o.escape_radius, "orbit escapes when max |x_i| exceeds this");
}

/// Lyapunov exponents with their convergence estimate.
struct LyapunovResult {
  Status status = Status::not_run;
  std::string message;
  Eigen::VectorXd exponents;        ///< λ_1 >= … >= λ_k (per iteration, natural log)
  Eigen::VectorXd standard_errors;  ///< standard error of each λ_i over the blocks
  double mean_log_det = 0.0;        ///< ⟨ln|det J|⟩ along the orbit (= Σλ_i when k = d)
  std::vector<Eigen::VectorXd> block_means;  ///< λ estimate of each block, in order (convergence plots)
  long long iterations = 0;         ///< map evaluations performed (transient included)
  JacobianSource jacobian = JacobianSource::analytic;
};

/// Kaplan–Yorke dimension D = j + Σ_{i<=j} λ_i / |λ_{j+1}|, j the largest index with
/// Σ_{i<=j} λ_i >= 0 (exponents sorted in decreasing order). 0 if λ_1 < 0; d if all
/// partial sums are non-negative. J. L. Kaplan, J. A. Yorke, Lect. Notes Math. 730, 204 (1979).
double kaplan_yorke_dimension(const Eigen::VectorXd& exponents);

/// Lyapunov spectrum of `map` from `x0`: qr_spectrum (Benettin's QR method, Householder)
/// over the map's tangent step, the frame Q (d×k) multiplied by the Jacobian each iteration;
/// λ_i is the average of ln|R_ii| per iteration. The standard error is the standard deviation
/// of block means over √blocks. Exact identity used in tests: Σ_{i<=d} ln|R_ii| = ln|det J|
/// at every step.
template <iterated_map M>
LyapunovResult lyapunov_spectrum(const M& map, const state_t<M>& x0, const LyapunovOptions& opt = {}) {
  constexpr int d = dimension_v<M>;
  using State = state_t<M>;
  using Frame = Eigen::Matrix<double, d, Eigen::Dynamic, 0, d, d>;
  validate(opt, d);
  const int k = opt.exponents == 0 ? d : opt.exponents;
  LyapunovResult r;
  r.jacobian = jacobian_source<M>();
  State x = x0;
  double log_det_sum = 0.0;
  // The tangent step of a map: one iteration, the frame multiplied by J(x).
  Progress progress("lyapunov iterations", opt.transient + opt.iterations);
  const auto step = [&](long long n, Frame& q) {
    progress.advance();
    const jacobian_t<M> j = jacobian(map, x);
    const State y = map(x);
    ++r.iterations;
    if (Status s = check_state(y, opt.escape_radius); s != Status::ok || !j.allFinite()) {
      r.status = s == Status::ok ? Status::non_finite : s;
      r.message = std::string(r.status == Status::escaped ? "orbit escaped" : "orbit or Jacobian became non-finite") +
                  " at iteration " + std::to_string(n + 1);
      return r.status;
    }
    x = y;
    const Frame jq = j * q;
    q = jq;
    if (n >= opt.transient) log_det_sum += std::log(std::abs(j.determinant()));
    return Status::ok;
  };
  QrSpectrum s = qr_spectrum(Frame(Frame::Identity(d, k)), step, {opt.transient, opt.iterations, opt.blocks, 1.0, true});
  if (s.singular) {
    r.status = Status::non_finite;
    r.message = "tangent map is singular on the orbit at iteration " + std::to_string(s.steps) +
                " (an exponent is -inf, e.g. a superstable orbit)";
  }
  if (s.status != Status::ok) return r;
  r.exponents = std::move(s.exponents);
  const double n_avg = static_cast<double>(opt.iterations);
  r.mean_log_det = log_det_sum / n_avg;
  r.standard_errors = std::move(s.standard_errors);
  r.block_means = std::move(s.block_means);
  // The identity Σ ln|R_ii| = ln|det J| holds at every step up to rounding: ~ d ε κ(JQ) in each
  // ln R_ii (Householder QR is backward stable), 1e-8 leaves room for condition numbers up to ~1e7;
  // plus the rounding of the two plain sums of n terms, at most n ε each relative to the terms'
  // size (Higham, Accuracy and Stability, 2nd ed., §4.2; measured 1.5e-11 for Hénon at n = 1e6).
  // Beyond it the tangent frame has collapsed (a growth ratio within one step beyond what double
  // precision holds): a status, not a number.
  if (k == d) {
    const double mismatch = r.exponents.sum() - r.mean_log_det;
    const double size = 1.0 + std::abs(r.mean_log_det) + r.exponents.cwiseAbs().sum();
    const double allowed = (1e-8 + 2.0 * n_avg * std::numeric_limits<double>::epsilon()) * size;
    if (!(std::abs(mismatch) <= allowed)) {
      r.status = Status::not_converged;
      r.message = "tangent frame collapsed: sum of exponents " + format_double(r.exponents.sum()) +
                  " but <ln|det J|> = " + format_double(r.mean_log_det) + " (allowed difference " +
                  format_double(allowed) + ")";
      return r;
    }
  }
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
