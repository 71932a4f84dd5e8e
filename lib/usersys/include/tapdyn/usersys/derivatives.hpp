// SPDX-License-Identifier: MIT
#pragma once
/// Exact derivatives of a user system, derived symbolically with GiNaC (C. Bauer, A. Frink,
/// R. Kreckel, "Introduction to the GiNaC framework for symbolic computation within the C++
/// programming language", J. Symbolic Comput. 33, 1 (2002)); docs/user-systems.md says why
/// GiNaC rather than SymEngine or SymPy.
#include <vector>

#include "tapdyn/usersys/equation_file.hpp"

namespace tapdyn::usersys {

/// Jacobians of the right-hand sides f (aux substituted), as resolved expressions.
struct Derivatives {
  int n = 0;                  ///< state dimension
  int m = 0;                  ///< parameter count
  std::vector<NodePtr> jx;    ///< ∂f_i/∂x_j, row-major n×n
  std::vector<NodePtr> jp;    ///< ∂f_i/∂p_k, row-major n×m
  std::vector<NodePtr> jt;    ///< ∂f_i/∂t (flows; zeros for maps)
};

/// Differentiates the equations of `s`. Piecewise pieces are differentiated piece by piece:
/// d/dx if(c, a, b) = if(c, a', b'); comparisons, floor, sign and heav have derivative 0;
/// d/dx mod(u, P) = u' − floor(u/P)·P'; |u|' = sign(u)·u'; min/max pick the branch's derivative.
Derivatives derive(const SystemSpec& s);

}  // namespace tapdyn::usersys
