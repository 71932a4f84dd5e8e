// SPDX-License-Identifier: MIT
#pragma once
// Shared by the Hamiltonian run, invariant and output files: the kind of a built system.
#include <type_traits>
#include <variant>

#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::hamiltonian::detail {

/// Index of alternative T in System (compare with system_index(name)).
template <class T, std::size_t I = 0>
constexpr std::size_t index_of() {
  if constexpr (std::is_same_v<std::variant_alternative_t<I, System>, T>) return I;
  else return index_of<T, I + 1>();
}

inline bool is_magnets(const System& s) { return std::holds_alternative<PointMagnets>(s); }
/// Coordinates per particle position: n for magnets, 2 for (BEC) vortices in the plane.
inline int space_dimension(const System& s) {
  if (const auto* m = std::get_if<PointMagnets>(&s)) return m->space_dimension;
  return 2;
}

}  // namespace tapdyn::hamiltonian::detail
