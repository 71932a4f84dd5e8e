// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectrum of a map by QR re-orthonormalisation of the tangent map.
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/analysis/qr_spectrum.hpp"
#include "tapdyn/core/jacobian.hpp"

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
  const auto step = [&](long long n, Frame& q) {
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
  r.mean_log_det = log_det_sum / static_cast<double>(opt.iterations);
  r.standard_errors = std::move(s.standard_errors);
  r.block_means = std::move(s.block_means);
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
