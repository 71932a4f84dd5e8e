// SPDX-License-Identifier: MIT
#pragma once
/// Concepts that constrain every generic algorithm: maps are values whose call
/// operator returns the image of a fixed-size Eigen state.
#include <Eigen/Core>
#include <concepts>
#include <type_traits>

namespace tapdyn {

/// State type of a system (`typename S::State`).
template <class S>
using state_t = typename S::State;

/// Jacobian type of a system with state dimension D: a D×D fixed-size matrix.
template <class S>
using jacobian_t = Eigen::Matrix<double, state_t<S>::RowsAtCompileTime, state_t<S>::RowsAtCompileTime>;

/// Compile-time state dimension.
template <class S>
inline constexpr int dimension_v = state_t<S>::RowsAtCompileTime;

/// A discrete-time system x ↦ f(x) on a fixed-size Eigen column vector.
template <class M>
concept iterated_map = requires(const M& m, const state_t<M>& x) {
  requires(state_t<M>::ColsAtCompileTime == 1);
  requires(state_t<M>::RowsAtCompileTime > 0);
  { m(x) } -> std::convertible_to<state_t<M>>;
};

/// A system that provides an analytic Jacobian `jacobian(x)`.
template <class M>
concept has_jacobian = requires(const M& m, const state_t<M>& x) {
  { m.jacobian(x) } -> std::convertible_to<jacobian_t<M>>;
};

/// A map whose coordinates live on circles: `periods()` returns, per coordinate,
/// the period of that coordinate (0 for an unwrapped coordinate). Distances used
/// for period detection are taken modulo these periods.
template <class M>
concept has_periods = requires(const M& m) {
  { m.periods() } -> std::convertible_to<state_t<M>>;
};

/// A piecewise-smooth map that labels the smooth piece used by the step from x
/// (`piece(x)`); a change of label along a branch is a border collision.
template <class M>
concept has_pieces = requires(const M& m, const state_t<M>& x) {
  { m.piece(x) } -> std::convertible_to<long long>;
};

/// A one-parameter family of maps: `family(p)` is the map at parameter value p.
template <class F>
concept map_family = requires(const F& f, double p) {
  { f(p) } -> iterated_map;
};

}  // namespace tapdyn
