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

/// The one central-difference Jacobian: J(:, i) = (g(x + hᵢeᵢ) − g(x − hᵢeᵢ)) / (2hᵢ) for any
/// function `g(State) -> State` (a map's image, a vector field at fixed t), column by column.
/// Step hᵢ = ∛ε · max(1, |xᵢ|): balances truncation O(h²) against round-off O(ε/h), giving an
/// error of about ε^(2/3) ≈ 4e-11 relative for smooth functions. The divisor is the step as
/// represented, (x + h) − (x − h), not 2h.
template <class J, class State, class G>
J central_difference_jacobian(G&& g, const State& x) {
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  J j;
  if constexpr (J::SizeAtCompileTime == Eigen::Dynamic) j.resize(x.size(), x.size());
  for (int i = 0; i < x.size(); ++i) {
    const double h = cbrt_eps * std::max(1.0, std::abs(x(i)));
    State xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const State fp = g(xp);
    const State fm = g(xm);
    j.col(i) = (fp - fm) / (xp(i) - xm(i));
  }
  return j;
}

/// Central-difference Jacobian of the map `m` at `x` (central_difference_jacobian).
template <iterated_map M>
jacobian_t<M> finite_difference_jacobian(const M& m, const state_t<M>& x) {
  return central_difference_jacobian<jacobian_t<M>>([&m](const state_t<M>& y) { return state_t<M>(m(y)); }, x);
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
