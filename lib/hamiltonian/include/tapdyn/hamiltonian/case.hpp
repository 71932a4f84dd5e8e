// SPDX-License-Identifier: MIT
#pragma once
/// Hamiltonian case files (docs/hamiltonian.md, data/cases/): flat TOML with the settings of
/// RunConfig's visit_fields (system, scheme, config, dt, steps, kirchhoff_units, omega0, radius,
/// trap, space_dimension), the particles as arrays `gamma = [...]`, `x = [...]` (N·n values),
/// `y = [...]` (vortices: y coordinates; magnets: velocities, default 0), and `description`.
#include <set>
#include <string>
#include <vector>

#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::hamiltonian {

struct CaseFile {
  std::string path;
  RunConfig settings;          ///< the values the file sets; RunConfig's defaults elsewhere
  std::set<std::string> keys;  ///< which settings the file sets
  std::vector<double> gamma, x, y;
};

/// Reads a case file, typed and strict: an unknown key, a value of the wrong type (an integer
/// key given 1.5 or "100", a number given "abc") or out of range (setting_error) is an
/// InvalidArgument naming the file, line, key, value and what is allowed; IoError if unreadable.
CaseFile read_case_file(const std::string& path);

}  // namespace tapdyn::hamiltonian
