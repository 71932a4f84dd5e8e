// SPDX-License-Identifier: MIT
#pragma once
/// Strict number parsing and shortest round-trip formatting.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace tapdyn {

/// Shortest decimal string that reads back to exactly `x` (std::to_chars).
/// Non-finite values are formatted as "nan", "inf", "-inf" (never written to data rows).
std::string format_double(double x);

namespace detail {
void append_non_finite(std::string& out, double x);
}

/// Appends format_double(x) to `out` without a temporary allocation. Inline: it is the
/// inner loop of every data writer (finite values go straight to std::to_chars).
inline void append_double(std::string& out, double x) {
  if (!std::isfinite(x)) [[unlikely]] {
    detail::append_non_finite(out, x);
    return;
  }
  char buf[32];  // the shortest round-trip form of a double has at most 24 characters
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

/// Parses a whole string as a finite double; throws InvalidArgument naming `what`
/// (e.g. "--set gamma") if the text is not a number, has trailing characters, or is
/// NaN or infinite.
double parse_double(std::string_view text, std::string_view what);

/// Parses a whole string as a 64-bit integer; accepts "1e6"-style exact integers.
/// Throws InvalidArgument naming `what` otherwise.
long long parse_integer(std::string_view text, std::string_view what);

}  // namespace tapdyn
