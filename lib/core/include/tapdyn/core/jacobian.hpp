// SPDX-License-Identifier: MIT
#pragma once
/// Jacobian of a map: analytic when the system has one, central differences otherwise.
#include <cmath>
#include <limits>
#include <algorithm>

#include "tapdyn/core/concepts.hpp"

namespace tapdyn {

/// Where a Jacobian came from.
enum class JacobianSource { analytic, finite_differences };

/// Central-difference Jacobian of `m` at `x`, column by column.
/// Step h_i = ∛ε · max(1, |x_i|): balances truncation O(h²) against round-off O(ε/h),
/// giving an error of about ε^(2/3) ≈ 4e-11 relative for smooth maps.
template <iterated_map M>
jacobian_t<M> finite_difference_jacobian(const M& m, const state_t<M>& x) {
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  jacobian_t<M> j;
  for (int i = 0; i < x.size(); ++i) {
    const double h = cbrt_eps * std::max(1.0, std::abs(x(i)));
    state_t<M> xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const state_t<M> fp = m(xp);
    const state_t<M> fm = m(xm);
    j.col(i) = (fp - fm) / (xp(i) - xm(i));
  }
  return j;
}

/// Jacobian of `m` at `x`: `m.jacobian(x)` when available, else central differences.
template <iterated_map M>
jacobian_t<M> jacobian(const M& m, const state_t<M>& x) {
  if constexpr (has_jacobian<M>) {
    return m.jacobian(x);
  } else {
    return finite_difference_jacobian(m, x);
  }
}

/// Which source `jacobian(m, x)` uses for map type M.
template <iterated_map M>
constexpr JacobianSource jacobian_source() {
  return has_jacobian<M> ? JacobianSource::analytic : JacobianSource::finite_differences;
}

}  // namespace tapdyn
