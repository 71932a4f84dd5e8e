// SPDX-License-Identifier: MIT
#include "tapdyn/core/number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "tapdyn/core/error.hpp"

namespace tapdyn {

void detail::append_non_finite(std::string& out, double x) {
  if (std::isnan(x)) out += "nan";
  else out += x > 0 ? "inf" : "-inf";
}

std::string format_double(double x) {
  std::string s;
  append_double(s, x);
  return s;
}

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}
}  // namespace

double parse_double(std::string_view text, std::string_view what) {
  const std::string_view t = trim(text);
  std::string_view body = t;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (body.empty() || ec == std::errc::invalid_argument || ptr != body.data() + body.size()) {
    throw InvalidArgument(std::string(what) + " = '" + std::string(text) +
                          "'; must be a finite decimal number");
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(v)) {
    throw InvalidArgument(std::string(what) + " = '" + std::string(text) +
                          "'; must be a finite number (not NaN or inf, |x| < 1.8e308)");
  }
  return v;
}

long long parse_integer(std::string_view text, std::string_view what) {
  const double v = parse_double(text, what);
  if (v != std::floor(v) || std::abs(v) > 9.007199254740992e15) {
    throw InvalidArgument(std::string(what) + " = '" + std::string(text) +
                          "'; must be an integer (|n| <= 2^53)");
  }
  return static_cast<long long>(v);
}

}  // namespace tapdyn
