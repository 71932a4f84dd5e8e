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

/// Lyapunov spectrum of `map` from `x0`: the tangent frame Q (d×k) is advanced by the
/// Jacobian and re-orthonormalised by Householder QR every step, and λ_i is the average
/// of ln|R_ii| (Benettin, Galgani, Giorgilli, Strelcyn, Meccanica 15, 9 (1980);
/// Eckmann & Ruelle, Rev. Mod. Phys. 57, 617 (1985)). Householder QR keeps Q orthogonal
/// to round-off where Gram–Schmidt loses orthogonality for strongly contracting maps.
/// The standard error is the standard deviation of block means over √blocks.
/// Exact identity used in tests: Σ_{i<=d} ln|R_ii| = ln|det J| at every step.
/// The QR stays in the header: it works on d×k fixed-size matrices with no heap
/// allocation, which a non-template function over dynamic matrices would add per step.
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
  Frame q = Frame::Identity(d, k);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(k), block_sum = Eigen::VectorXd::Zero(k);
  std::vector<Eigen::VectorXd>& block_means = r.block_means;
  const long long block_len = opt.iterations / opt.blocks;
  long long in_block = 0;
  double log_det_sum = 0.0;
  Eigen::HouseholderQR<Frame> qr(d, k);
  const long long total = opt.transient + opt.iterations;
  Progress progress("lyapunov iterations", total);
  for (long long n = 0; n < total; ++n) {
    progress.advance();
    const jacobian_t<M> j = jacobian(map, x);
    const State y = map(x);
    ++r.iterations;
    if (Status s = check_state(y, opt.escape_radius); s != Status::ok || !j.allFinite()) {
      r.status = s == Status::ok ? Status::non_finite : s;
      r.message = std::string(r.status == Status::escaped ? "orbit escaped" : "orbit or Jacobian became non-finite") +
                  " at iteration " + std::to_string(n + 1);
      return r;
    }
    x = y;
    const Frame jq = j * q;
    qr.compute(jq);
    q = qr.householderQ() * Frame::Identity(d, k);
    if (n < opt.transient) continue;
    bool degenerate = false;
    for (int i = 0; i < k; ++i) {
      const double rii = std::abs(qr.matrixQR()(i, i));
      if (!(rii > 0.0)) degenerate = true;
      const double l = std::log(rii);
      sum(i) += l;
      block_sum(i) += l;
    }
    if (degenerate) {
      r.status = Status::non_finite;
      r.message = "tangent map is singular on the orbit at iteration " + std::to_string(n + 1) +
                  " (an exponent is -inf, e.g. a superstable orbit)";
      return r;
    }
    log_det_sum += std::log(std::abs(j.determinant()));
    if (++in_block == block_len && static_cast<int>(block_means.size()) < opt.blocks) {
      block_means.push_back(block_sum / static_cast<double>(block_len));
      block_sum.setZero();
      in_block = 0;
    }
  }
  const double n_avg = static_cast<double>(opt.iterations);
  r.exponents = sum / n_avg;
  r.mean_log_det = log_det_sum / n_avg;
  r.standard_errors = Eigen::VectorXd::Zero(k);
  const double b = static_cast<double>(block_means.size());
  for (const auto& m : block_means) {
    Eigen::VectorXd dev = m - sum / n_avg;
    r.standard_errors += dev.cwiseProduct(dev);
  }
  r.standard_errors = (r.standard_errors / (b * (b - 1.0))).cwiseSqrt();
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
