// SPDX-License-Identifier: MIT
#include "tapdyn/core/spec.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/units.hpp"

namespace tapdyn {

namespace {
std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

std::string flag(std::string_view what, std::string_view text) {
  return std::string(what) + " '" + std::string(text) + "'";
}

/// Position of the '=' after a non-empty NAME; throws "FLAG 'TEXT': expected FORM" otherwise.
std::size_t name_end(std::string_view text, std::string_view what, std::string_view form) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) throw InvalidArgument(flag(what, text) + ": expected " + std::string(form));
  return eq;
}
}  // namespace

Assignment parse_assignment(std::string_view text, std::string_view what) {
  const std::size_t eq = name_end(text, what, "NAME=VALUE");
  Assignment a;
  a.name = std::string(text.substr(0, eq));
  Quantity q = parse_quantity(text.substr(eq + 1), std::string(what) + " " + a.name);
  a.value = q.value;
  a.unit = std::move(q.unit);
  return a;
}

ParamInterval parse_param_interval(std::string_view text, std::string_view what) {
  const std::size_t eq = name_end(text, what, "NAME=FROM:TO");
  const auto parts = split(text.substr(eq + 1), ':');
  if (parts.size() != 2) throw InvalidArgument(flag(what, text) + ": expected NAME=FROM:TO");
  ParamInterval r;
  r.name = std::string(text.substr(0, eq));
  r.from = parse_double(parts[0], std::string(what) + " FROM");
  r.to = parse_double(parts[1], std::string(what) + " TO");
  return r;
}

std::string_view to_string(GridScale s) { return s == GridScale::log ? "log" : "linear"; }

double ParamRange::value(long long i) const {
  if (count == 1) return from;
  if (i == count - 1) return to;
  const double n = static_cast<double>(count - 1), k = static_cast<double>(i);
  if (scale == GridScale::log) return from * std::pow(to / from, k / n);
  // Weighted form (symmetric in the ends), then snapped to the shortest decimal within
  // 2 ulp: decimal grids come out as typed (2.82:3.52:8 gives 3.22, not the
  // 3.2199999999999998 of plain double arithmetic). The shift is <= 2 ulp, far below
  // any grid spacing, so the grid stays strictly monotone.
  const double v = (from * (n - k) + to * k) / n;
  const double tol = 2 * (std::nextafter(std::abs(v), INFINITY) - std::abs(v));
  // to_chars/from_chars round correctly (as snprintf %.*g and strtod do) without the
  // locale and format-string work: 2.6 ms instead of 7 ms for a 2000-value grid.
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
    double y = 0.0;
    std::from_chars(buf, end, y);
    if (ec == std::errc{} && std::abs(y - v) <= tol) return y;
  }
  return v;
}

std::string ParamRange::to_string() const {
  std::string s = format_double(from) + ":" + format_double(to) + ":" + std::to_string(count);
  if (scale == GridScale::log) s += ":log";
  return s;
}

ParamRange parse_param_range(std::string_view text, std::string_view what) {
  const std::size_t eq = name_end(text, what, "NAME=FROM:TO:COUNT[:log]");
  ParamRange r;
  r.name = std::string(text.substr(0, eq));
  const auto parts = split(text.substr(eq + 1), ':');
  const std::string w = std::string(what) + " " + r.name;
  if (parts.size() == 1) {
    r.from = r.to = parse_double(parts[0], w);
    r.count = 1;
    return r;
  }
  if (parts.size() < 3 || parts.size() > 4) {
    throw InvalidArgument(flag(what, text) + ": expected NAME=FROM:TO:COUNT[:log]");
  }
  r.from = parse_double(parts[0], w + " FROM");
  r.to = parse_double(parts[1], w + " TO");
  r.count = parse_integer(parts[2], w + " COUNT");
  if (parts.size() == 4) {
    if (parts[3] == "log") {
      r.scale = GridScale::log;
    } else if (parts[3] == "lin" || parts[3] == "linear") {
      r.scale = GridScale::linear;
    } else {
      throw InvalidArgument(flag(what, text) + ": grid scale '" + std::string(parts[3]) +
                            "'; allowed: lin, log");
    }
  }
  if (r.count < 1) {
    throw InvalidArgument(w + " COUNT = " + std::to_string(r.count) + "; must be >= 1");
  }
  if (r.count > 1 && r.from > r.to) {
    throw InvalidArgument(w + " FROM = " + format_double(r.from) + " > TO = " +
                          format_double(r.to) + "; FROM must be <= TO when COUNT > 1 "
                          "(use --descending to sweep downwards)");
  }
  if (r.count > 1 && r.from == r.to) {
    throw InvalidArgument(w + " FROM = TO = " + format_double(r.from) +
                          " with COUNT = " + std::to_string(r.count) + "; an empty interval needs COUNT = 1");
  }
  if (r.scale == GridScale::log && !(r.from > 0.0 && r.to > 0.0)) {
    throw InvalidArgument(w + " = " + r.to_string() + "; a log grid needs FROM > 0 and TO > 0");
  }
  return r;
}

std::vector<double> parse_list(std::string_view text, std::string_view what) {
  std::vector<double> out;
  for (auto part : split(text, ',')) out.push_back(parse_double(part, what));
  return out;
}

long long Shard::begin(long long size) const { return (index - 1) * size / count; }
long long Shard::end(long long size) const { return index * size / count; }

Shard parse_shard(std::string_view text, std::string_view what) {
  const auto parts = split(text, '/');
  if (parts.size() != 2) throw InvalidArgument(flag(what, text) + ": expected K/N, e.g. 2/8");
  Shard s;
  s.index = parse_integer(parts[0], std::string(what) + " K");
  s.count = parse_integer(parts[1], std::string(what) + " N");
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InvalidArgument(flag(what, text) + ": must satisfy 1 <= K <= N");
  }
  return s;
}

}  // namespace tapdyn
