// SPDX-License-Identifier: MIT
#pragma once
/// The one QR Lyapunov spectrum loop: a tangent frame advanced by a caller's tangent step
/// (one map iteration, one flow interval) and re-orthonormalised by Householder QR.
#include <Eigen/Core>
#include <Eigen/QR>
#include <cmath>
#include <vector>

#include "tapdyn/core/status.hpp"

namespace tapdyn::analysis {

/// How many tangent steps `qr_spectrum` takes and how it averages them.
struct QrSpectrumPlan {
  long long transient = 0;  ///< steps before averaging; they align the frame (>= 0)
  long long averaged = 0;   ///< steps averaged over (>= blocks)
  int blocks = 20;          ///< blocks for the standard error (>= 2)
  double unit = 1.0;        ///< length of one step: λ_i = ⟨ln|R_ii|⟩ / unit (1: a map iteration)
  bool stop_if_singular = true;  ///< stop at the first step with R_ii = 0 (else λ_i becomes −∞)
};

/// What `qr_spectrum` found, for every column of the frame.
struct QrSpectrum {
  Status status = Status::not_run;  ///< ok; the failing step's status; non_finite if singular
  long long steps = 0;              ///< tangent steps attempted, the failing one included
  bool singular = false;            ///< stopped because an R_ii vanished (stop_if_singular)
  Eigen::VectorXd exponents;        ///< ⟨ln|R_ii|⟩ / unit over the averaged steps
  Eigen::VectorXd standard_errors;  ///< standard deviation of the block means / √blocks
  std::vector<Eigen::VectorXd> block_means;  ///< estimate of each block, in order
};

/// Benettin's QR method (G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, Meccanica 15,
/// 9 (1980); J.-P. Eckmann, D. Ruelle, Rev. Mod. Phys. 57, 617 (1985)) over a tangent step.
/// Each step, `step(n, q)` advances the caller's state and replaces the frame q (d×k,
/// orthonormal columns) by its tangent image DΦ·q, returning Status::ok or the reason it could
/// not (the loop then stops with that status). The image is factorised q = QR by Householder
/// QR, which keeps Q orthogonal to round-off where Gram–Schmidt loses it for strongly
/// contracting systems, and Q (thin, d×k) becomes the next frame; after `plan.transient`
/// steps, ln|R_ii| / unit is averaged. Exact identity: Σ_{i<=d} ln|R_ii| = ln|det DΦ| per step.
/// A template so that fixed-size frames need no heap allocation per step.
template <class Frame, class Step>
QrSpectrum qr_spectrum(Frame q, Step&& step, const QrSpectrumPlan& plan) {
  QrSpectrum r;
  const int k = static_cast<int>(q.cols());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(k), block_sum = Eigen::VectorXd::Zero(k);
  const long long block_len = plan.averaged / plan.blocks;
  long long in_block = 0;
  Eigen::HouseholderQR<Frame> qr(q.rows(), q.cols());
  for (long long n = 0; n < plan.transient + plan.averaged; ++n) {
    ++r.steps;
    if (const Status s = step(n, q); s != Status::ok) {
      r.status = s;
      return r;
    }
    qr.compute(q);
    if constexpr (Frame::ColsAtCompileTime == Frame::RowsAtCompileTime && Frame::RowsAtCompileTime != Eigen::Dynamic)
      q = qr.householderQ();
    else
      q = qr.householderQ() * Frame::Identity(q.rows(), k);
    if (n < plan.transient) continue;
    bool singular = false;
    for (int i = 0; i < k; ++i) {
      const double rii = std::abs(qr.matrixQR()(i, i));
      if (!(rii > 0.0)) singular = true;
      const double l = std::log(rii) / plan.unit;
      sum(i) += l;
      block_sum(i) += l;
    }
    if (singular && plan.stop_if_singular) {
      r.status = Status::non_finite;
      r.singular = true;
      return r;
    }
    if (++in_block == block_len && static_cast<int>(r.block_means.size()) < plan.blocks) {
      r.block_means.push_back(block_sum / static_cast<double>(block_len));
      block_sum.setZero();
      in_block = 0;
    }
  }
  r.exponents = sum / static_cast<double>(plan.averaged);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(k);
  const double b = static_cast<double>(r.block_means.size());
  for (const auto& m : r.block_means) var += (m - r.exponents).cwiseAbs2();
  r.standard_errors = (var / (b * (b - 1.0))).cwiseSqrt();
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
