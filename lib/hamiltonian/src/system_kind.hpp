// SPDX-License-Identifier: MIT
#pragma once
// Shared by the Hamiltonian run and invariant files: the kind of a built system.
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

using hamiltonian::is_magnets;  // run.hpp
using hamiltonian::space_dimension;

}  // namespace tapdyn::hamiltonian::detail
