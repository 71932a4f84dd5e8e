// SPDX-License-Identifier: MIT
#pragma once
/// Strict number parsing and shortest round-trip formatting.
#include <string>
#include <string_view>

namespace tapdyn {

/// Shortest decimal string that reads back to exactly `x` (std::to_chars).
/// Non-finite values are formatted as "nan", "inf", "-inf" (never written to data rows).
std::string format_double(double x);

/// Appends format_double(x) to `out` without a temporary allocation.
void append_double(std::string& out, double x);

/// Parses a whole string as a finite double; throws InvalidArgument naming `what`
/// (e.g. "--set gamma") if the text is not a number, has trailing characters, or is
/// NaN or infinite.
double parse_double(std::string_view text, std::string_view what);

/// Parses a whole string as a 64-bit integer; accepts "1e6"-style exact integers.
/// Throws InvalidArgument naming `what` otherwise.
long long parse_integer(std::string_view text, std::string_view what);

}  // namespace tapdyn
