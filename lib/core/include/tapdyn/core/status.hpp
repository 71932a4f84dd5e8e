// SPDX-License-Identifier: MIT
#pragma once
/// Outcome of an analysis run. Numerical failure is a status, never an exception.
#include <string_view>

namespace tapdyn {

/// What happened to one run of a method. Integer codes are stable: they are written
/// into data files (column `status`) and documented in docs/formats.md.
enum class Status : int {
  ok = 0,             ///< the method completed and its numbers are meaningful
  escaped = 1,        ///< the orbit left the escape radius (diverged)
  non_finite = 2,     ///< the state became NaN/inf, or a derived map had no image
  not_converged = 3,  ///< an iterative solve did not reach its tolerance
  not_run = 4,        ///< the method was not started (default value)
  overlap_exceeded = 5,  ///< a DEM contact overlap exceeded its limit (time step too long or K1 too soft)
};

/// Lower-case name of a status ("ok", "escaped", ...).
std::string_view to_string(Status s);

/// Integer code of a status as written into data files.
constexpr int code(Status s) { return static_cast<int>(s); }

}  // namespace tapdyn
