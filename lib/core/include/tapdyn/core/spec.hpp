// SPDX-License-Identifier: MIT
#pragma once
/// Parsing of the command line's small specification languages:
/// `NAME=VALUE`, `NAME=FROM:TO:COUNT[:log]`, `NAME=FROM:TO`, `X,Y,...` and `K/N`.
#include <string>
#include <utility>
#include <string_view>
#include <vector>

namespace tapdyn {

/// One `NAME=VALUE` assignment. VALUE may carry a unit ("a=0.15cm", core/units.hpp); it is
/// converted to the parameter's declared unit where the assignment is bound to a system
/// (SystemInfo::bound_value). `unit` is "" for a bare number (taken in the declared unit).
struct Assignment {
  std::string name;
  double value = 0.0;
  std::string unit;  ///< as written ("cm", "mm"); empty: the parameter's declared unit
  Assignment() = default;
  Assignment(std::string n, double v, std::string u = {}) : name(std::move(n)), value(v), unit(std::move(u)) {}
};

/// Parses "NAME=VALUE[UNIT]" (VALUE a finite number, UNIT one of core/units.hpp's).
/// `what` names the flag in messages.
Assignment parse_assignment(std::string_view text, std::string_view what);

/// Grid spacing of a parameter range.
enum class GridScale { linear, log };
std::string_view to_string(GridScale s);

/// A one-parameter grid `NAME=FROM:TO:COUNT[:log]`: COUNT values from FROM to TO inclusive.
/// COUNT = 1 gives the single value FROM (and requires FROM == TO or TO omitted).
struct ParamRange {
  std::string name;
  double from = 0.0;
  double to = 0.0;
  long long count = 1;
  GridScale scale = GridScale::linear;

  /// The i-th grid value (0 <= i < count). Linear: (from·(n − i) + to·i)/n with n = count − 1,
  /// snapped to the shortest decimal within 2 ulp (so 2.82:3.52:8 gives 3.22 exactly as
  /// typed); log: from·(to/from)^(i/n). value(0) == from and value(count − 1) == to exactly.
  double value(long long i) const;
  /// "FROM:TO:COUNT[:log]" as given (shortest round-trip numbers).
  std::string to_string() const;
};

/// Parses and validates "NAME=FROM:TO:COUNT[:log|:lin]" (or "NAME=VALUE" for one value):
/// COUNT >= 1; FROM <= TO when COUNT > 1; FROM, TO > 0 for log grids.
ParamRange parse_param_range(std::string_view text, std::string_view what);

/// A parameter interval `NAME=FROM:TO` (continuation: no grid, FROM and TO in either order).
struct ParamInterval {
  std::string name;
  double from = 0.0;
  double to = 0.0;
};

/// Parses "NAME=FROM:TO" (FROM, TO finite numbers). `what` names the flag in messages.
ParamInterval parse_param_interval(std::string_view text, std::string_view what);

/// Parses "X,Y,..." into finite numbers.
std::vector<double> parse_list(std::string_view text, std::string_view what);

/// A contiguous slice of a grid: the k-th (1-based) of n.
struct Shard {
  long long index = 1;  ///< k, 1 <= k <= n
  long long count = 1;  ///< n >= 1
  /// First grid index of this slice, and one past the last, for a grid of `size` points:
  /// [floor((k−1)·size/n), floor(k·size/n)).
  long long begin(long long size) const;
  long long end(long long size) const;
  bool whole() const { return count == 1; }
};

/// Parses "K/N" with 1 <= K <= N.
Shard parse_shard(std::string_view text, std::string_view what);

}  // namespace tapdyn
