// SPDX-License-Identifier: MIT
#pragma once
// Helpers for the bihamiltonian tests: find rows of a report, worst residual of a kind.
#include <algorithm>
#include <string>

#include "tapdyn/bihamiltonian/checks.hpp"

namespace tapdyn::testing {

/// Largest residual among rows of `check` (all rows if empty) whose verdict is not INFO.
inline double worst(const bihamiltonian::CheckReport& r, const std::string& check) {
  double w = 0.0;
  for (const auto& row : r.rows)
    if ((check.empty() || row.check == check) && row.verdict != "INFO") w = std::max(w, row.residual);
  return w;
}

/// The residual of the row with this check and subject; -1 if absent.
inline double residual(const bihamiltonian::CheckReport& r, const std::string& check, const std::string& subject) {
  for (const auto& row : r.rows)
    if (row.check == check && row.subject == subject) return row.residual;
  return -1.0;
}

inline int count(const bihamiltonian::CheckReport& r, const std::string& check) {
  return static_cast<int>(std::count_if(r.rows.begin(), r.rows.end(), [&](const auto& row) { return row.check == check; }));
}

}  // namespace tapdyn::testing
