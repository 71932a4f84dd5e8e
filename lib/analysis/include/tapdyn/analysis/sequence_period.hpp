// SPDX-License-Identifier: MIT
#pragma once
/// Period of a measured sequence of section vectors (a DEM column's taps, one vector per tap).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::analysis {

struct SequencePeriodOptions {
  int max_period = 8;       ///< largest period looked for (>= 1)
  double tolerance = 1e-3;  ///< |x_(n+p),i − x_n,i| <= tolerance · s_i, s_i = max |x_i| over the window (> 0)
  int repeats = 3;          ///< the last repeats · p pairs (n, n + p) must all agree (>= 1)
};
inline void validate(const SequencePeriodOptions& o) {
  if (o.max_period < 1) throw InvalidArgument("SequencePeriodOptions::max_period = " + std::to_string(o.max_period) + "; must be >= 1");
  if (!(o.tolerance > 0.0))
    throw InvalidArgument("SequencePeriodOptions::tolerance = " + format_double(o.tolerance) + "; must be > 0");
  if (o.repeats < 1) throw InvalidArgument("SequencePeriodOptions::repeats = " + std::to_string(o.repeats) + "; must be >= 1");
}

/// Smallest p in [1, max_period] such that the last repeats·p pairs (x_n, x_(n+p)) of the sequence
/// agree componentwise to tolerance · s_i, with s_i the largest |x_i| over the pairs' window (1e-300
/// if that is 0, so an exactly constant component always agrees); 0 if none (too short, aperiodic,
/// or of a period above max_period). Relative to each component's scale because a measured sequence
/// (DEM) repeats only to its own noise (the tap start's alignment with the time step), not to
/// round-off. A period-p sequence is also period 2p: the smallest p is returned.
inline int sequence_period(const std::vector<Eigen::VectorXd>& xs, const SequencePeriodOptions& o = {}) {
  validate(o);
  const long long m = static_cast<long long>(xs.size());
  for (int p = 1; p <= o.max_period; ++p) {
    const long long pairs = static_cast<long long>(o.repeats) * p;
    const long long first = m - p - pairs;  // first n of the window
    if (first < 0) return 0;
    const Eigen::Index d = xs.front().size();
    Eigen::VectorXd scale = Eigen::VectorXd::Constant(d, 1e-300);
    for (long long n = first; n < m; ++n) scale = scale.cwiseMax(xs[static_cast<std::size_t>(n)].cwiseAbs());
    bool ok = true;
    for (long long n = first; n < m - p && ok; ++n) {
      const Eigen::VectorXd diff = (xs[static_cast<std::size_t>(n + p)] - xs[static_cast<std::size_t>(n)]).cwiseAbs();
      for (Eigen::Index i = 0; i < d && ok; ++i) ok = diff(i) <= o.tolerance * scale(i);
    }
    if (ok) return p;
  }
  return 0;
}

}  // namespace tapdyn::analysis
