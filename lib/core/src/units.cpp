// SPDX-License-Identifier: MIT
#include "tapdyn/core/units.hpp"

#include <array>
#include <charconv>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn {

namespace {
// Exponents of length, time, mass and plane angle.
struct Dimension {
  int length = 0, time = 0, mass = 0, angle = 0;
  bool operator==(const Dimension&) const = default;
};

struct Unit {
  std::string_view name;
  Dimension dim;
  double si;  // value of one unit in SI (m, s, kg, rad)
};

constexpr Dimension none{}, length{1, 0, 0, 0}, time_d{0, 1, 0, 0}, frequency{0, -1, 0, 0},
    angular_frequency{0, -1, 0, 1}, velocity{1, -1, 0, 0}, acceleration{1, -2, 0, 0}, mass{0, 0, 1, 0},
    density{-3, 0, 1, 0}, stiffness{0, -2, 1, 0}, angle{0, 0, 0, 1};

// The units tapdyn's quantities are declared in, and their SI and CGS neighbours. The exact
// factors are the definitions (1 dyn = 1e-5 N, so 1 dyn/cm = 1e-3 N/m).
constexpr std::array<Unit, 31> table{{
    {"1", none, 1.0},
    {"m", length, 1.0},          {"cm", length, 1e-2},       {"mm", length, 1e-3},
    {"um", length, 1e-6},        {"µm", length, 1e-6},
    {"s", time_d, 1.0},          {"ms", time_d, 1e-3},       {"us", time_d, 1e-6},
    {"µs", time_d, 1e-6},
    {"Hz", frequency, 1.0},      {"kHz", frequency, 1e3},    {"1/s", frequency, 1.0},
    {"rad/s", angular_frequency, 1.0},
    {"m/s", velocity, 1.0},      {"cm/s", velocity, 1e-2},   {"mm/s", velocity, 1e-3},
    {"m/s^2", acceleration, 1.0}, {"cm/s^2", acceleration, 1e-2}, {"m/s2", acceleration, 1.0},
    {"cm/s2", acceleration, 1e-2},
    {"kg", mass, 1.0},           {"g", mass, 1e-3},
    {"kg/m^3", density, 1.0},    {"g/cm^3", density, 1e3},   {"kg/m3", density, 1.0},
    {"g/cm3", density, 1e3},
    {"N/m", stiffness, 1.0},     {"dyn/cm", stiffness, 1e-3},
    {"rad", angle, 1.0},         {"deg", angle, 0.017453292519943295},
}};

const Unit* find_unit(std::string_view name) {
  for (const auto& u : table)
    if (u.name == name) return &u;
  return nullptr;
}

std::string_view dimension_name(const Dimension& d) {
  if (d == length) return "a length";
  if (d == time_d) return "a time";
  if (d == frequency) return "a frequency";
  if (d == angular_frequency) return "an angular frequency";
  if (d == velocity) return "a velocity";
  if (d == acceleration) return "an acceleration";
  if (d == mass) return "a mass";
  if (d == density) return "a density";
  if (d == stiffness) return "a stiffness";
  if (d == angle) return "an angle";
  return "a pure number";
}

std::string_view trim_view(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool starts_like_unit(std::string_view rest) {
  if (rest.empty()) return false;
  const unsigned char c = static_cast<unsigned char>(rest.front());
  // Letters, '1/s', and the UTF-8 lead byte of µ; anything else (".3", "e", ",") is a bad number.
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == 0xC2 || rest.starts_with("1/");
}
}  // namespace

bool is_known_unit(std::string_view unit) { return find_unit(unit) != nullptr; }

std::string known_units(std::string_view like) {
  const Unit* ref = find_unit(like);
  std::string s;
  for (const auto& u : table) {
    if (ref && !(u.dim == ref->dim)) continue;
    if (u.name == "1" && ref == nullptr) continue;
    s += (s.empty() ? "" : ", ") + std::string(u.name);
  }
  return s;
}

Quantity parse_quantity(std::string_view text, std::string_view what) {
  const std::string_view t = trim_view(text);
  // The longest prefix that reads as a number; the rest, if it looks like a word, is a unit.
  std::string_view body = t;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  const std::string_view rest = ec == std::errc::invalid_argument
                                    ? std::string_view{}
                                    : trim_view(body.substr(static_cast<std::size_t>(ptr - body.data())));
  if (ec == std::errc::invalid_argument || !starts_like_unit(rest)) {
    return Quantity{parse_double(text, what), {}};  // bare number (or its one-line error)
  }
  const double value = parse_double(body.substr(0, static_cast<std::size_t>(ptr - body.data())), what);
  // An unknown unit is refused where it is converted (convert_unit): a system's own scaled unit
  // ("rad/time") is accepted there when it is exactly the declared one.
  return Quantity{value, std::string(rest)};
}

double convert_unit(double value, std::string_view from, std::string_view to, std::string_view what) {
  if (from.empty() || from == to) return value;
  const Unit* f = find_unit(from);
  const Unit* g = find_unit(to);
  if (!f) {
    throw InvalidArgument(std::string(what) + ": unknown unit '" + std::string(from) + "'; known units: " + known_units());
  }
  if (!g) {
    throw InvalidArgument(std::string(what) + " is in '" + std::string(to) +
                          "', the system's own scaled units; give a bare number (not '" + std::string(from) + "')");
  }
  if (!(f->dim == g->dim)) {
    std::string hint;
    if ((f->dim == frequency && g->dim == angular_frequency) || (f->dim == angular_frequency && g->dim == frequency))
      hint = " (omega = 2 pi f: convert explicitly)";
    throw InvalidArgument(std::string(what) + " is " + std::string(dimension_name(g->dim)) + " (" + std::string(to) +
                          "); '" + std::string(from) + "' is " + std::string(dimension_name(f->dim)) + hint +
                          "; allowed units: " + known_units(to));
  }
  const double x = value * (f->si / g->si);
  if (!std::isfinite(x)) {
    throw InvalidArgument(std::string(what) + " = " + format_double(value) + " " + std::string(from) + " is " +
                          format_double(x) + " " + std::string(to) + "; must be finite");
  }
  return x;
}

double parse_in_unit(std::string_view text, std::string_view to, std::string_view what) {
  const Quantity q = parse_quantity(text, what);
  return convert_unit(q.value, q.unit, to, what);
}

std::string_view unit_in_text(std::string_view text) {
  std::size_t pos = 0;
  while ((pos = text.find('(', pos)) != std::string_view::npos) {
    const std::size_t close = text.find(')', pos);
    if (close == std::string_view::npos) break;
    const std::string_view inside = text.substr(pos + 1, close - pos - 1);
    if (const Unit* u = find_unit(inside); u && u->name != "1") return u->name;
    pos = close;
  }
  return {};
}

}  // namespace tapdyn
