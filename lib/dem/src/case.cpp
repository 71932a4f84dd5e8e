// SPDX-License-Identifier: MIT
#include "tapdyn/dem/case.hpp"

#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <toml++/toml.h>
#include <type_traits>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/units.hpp"

namespace tapdyn::dem {

std::vector<std::string> case_keys() {
  DemCase c;
  std::vector<std::string> keys;
  visit_fields(c, [&keys](std::string_view name, auto&, const char*) { keys.emplace_back(name); });
  return keys;
}

namespace {
std::string key_list() {
  std::string s = "kind";
  for (const auto& k : case_keys()) s += (s.empty() ? "" : ", ") + k;
  return s;
}

[[noreturn]] void unknown_key(std::string_view key, const std::string& where) {
  throw InvalidArgument("unknown case key '" + std::string(key) + "'" + where + "; valid keys: " + key_list());
}

std::string unit_or_pure(const char* doc) {
  const std::string_view u = unit_in_text(doc);
  return u.empty() ? std::string("a pure number") : std::string(u);
}

bool parse_bool(std::string_view text, std::string_view what) {
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  throw InvalidArgument(std::string(what) + " = '" + std::string(text) + "'; must be true or false");
}

// Sets a field from a TOML node; returns false if the key is unknown.
bool set_from_node(DemCase& c, std::string_view key, const toml::node& node, const std::string& file) {
  bool found = false;
  visit_fields(c, [&](std::string_view name, auto& ref, const char* doc) {
    if (name != key) return;
    found = true;
    using T = std::remove_reference_t<decltype(ref)>;
    const std::string what = "case key '" + std::string(key) + "' in " + file;
    if constexpr (std::is_same_v<T, double>) {
      // A number in the key's documented unit, or a string with an explicit unit ("1.5 mm").
      if (auto d = node.value<double>(); d && (node.is_floating_point() || node.is_integer())) ref = *d;
      else if (auto text = node.as_string()) ref = parse_in_unit(text->get(), unit_in_text(doc), what);
      else throw InvalidArgument(what + " must be a number (in " + unit_or_pure(doc) + "), or a string with a unit");
      if (!std::isfinite(ref)) throw InvalidArgument(what + " must be finite");
    } else if constexpr (std::is_same_v<T, long long>) {
      if (auto i = node.as_integer()) ref = i->get();
      else throw InvalidArgument(what + " must be an integer");
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto b = node.as_boolean()) ref = b->get();
      else throw InvalidArgument(what + " must be true or false");
    } else {
      if (auto s = node.as_string()) ref = s->get();
      else throw InvalidArgument(what + " must be a string");
    }
  });
  return found;
}
}  // namespace

DemCase load_case(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw IoError("cannot read case file '" + path + "': it is a directory");
  {
    std::ifstream probe(path);
    if (!probe) throw IoError("cannot read case file '" + path + "'");
  }
  toml::table table;
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InvalidArgument("case file '" + path + "' line " + std::to_string(b.line) + ": " +
                          std::string(e.description()));
  }
  // A case file states its kind and the keys that define the physics: a truncated or empty file
  // is an error naming what is missing, never a run of the defaults.
  const toml::node* kind = table.get("kind");
  if (kind == nullptr)
    throw InvalidArgument("case file '" + path + "': no 'kind' key; a tapped-column case (dem, bsr, compare) starts with "
                          "kind = \"dem\"");
  const auto kind_text = kind->value<std::string>();
  if (!kind_text || (*kind_text != "dem" && *kind_text != "bsr"))
    throw InvalidArgument("case file '" + path + "' line " + std::to_string(kind->source().begin.line) +
                          ": kind must be \"dem\" (or \"bsr\": the same tapped-column case) for dem, bsr and compare");
  DemCase c;
  for (const auto& [key, node] : table) {
    if (key.str() == "kind") continue;
    if (!set_from_node(c, key.str(), node, path)) unknown_key(key.str(), " in " + path);
  }
  std::vector<const char*> required{"n_spheres", "diameter", "density", "restitution", "floor"};
  if (c.floor != "fixed") required.push_back("amplitude");
  if (c.floor == "periodic" || c.floor == "vibration") required.push_back("frequency");
  for (const char* key : required)
    if (!table.contains(key))
      throw InvalidArgument("case file '" + path + "': no '" + key + "' key; a column case must give n_spheres, diameter, "
                            "density, restitution and floor (with amplitude, and frequency for periodic or vibration)");
  return c;
}

void apply_setting(DemCase& c, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InvalidArgument("--set '" + std::string(assignment) + "'; expected KEY=VALUE");
  const std::string_view key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  bool found = false;
  visit_fields(c, [&](std::string_view name, auto& ref, const char* doc) {
    if (name != key) return;
    found = true;
    using T = std::remove_reference_t<decltype(ref)>;
    const std::string what = "--set " + std::string(key);
    if constexpr (std::is_same_v<T, double>) ref = parse_in_unit(text, unit_in_text(doc), what);
    else if constexpr (std::is_same_v<T, long long>) ref = parse_integer(text, what);
    else if constexpr (std::is_same_v<T, bool>) ref = parse_bool(text, what);
    else ref = std::string(text);
  });
  if (!found) unknown_key(key, " (--set)");
}

namespace {
void require(bool ok, const char* key, double value, const char* constraint) {
  if (!ok) throw InvalidArgument(std::string(key) + " = " + format_double(value) + "; " + constraint);
}
}  // namespace

double output_times(const DemCase& c) {
  return c.duration > 0.0 && c.output_interval > 0.0 ? c.duration / c.output_interval + 2.0 : 2.0;
}

double memory_estimate(const DemCase& c) {
  const double n = static_cast<double>(c.n_spheres), records = output_times(c);
  constexpr double text = 25.0;  // characters a number in a data file, at most (shortest round-trip form)
  const double state = vector_bytes(n, 24.0 * 8.0);
  const double trajectories = c.write_trajectories ? records * (1.0 + 2.0 * n) * (8.0 + text) : 0.0;
  const double samples = c.write_com || c.write_energy ? records * (static_cast<double>(sizeof(Sample)) + 10.0 * text) : 0.0;
  return state + trajectories + samples;
}

std::string size_keys(const DemCase& c) {
  return "case keys n_spheres = " + std::to_string(c.n_spheres) + ", duration = " + format_double(c.duration) +
         " s, output_interval = " + format_double(c.output_interval) + " s (" + format_double(std::floor(output_times(c))) +
         " output times)";
}

DemSetup build(const DemCase& c) {
  if (c.n_spheres < 1) throw InvalidArgument("n_spheres = " + std::to_string(c.n_spheres) + "; must be >= 1");
  require_memory(memory_estimate(c), size_keys(c));  // before the per-sphere arrays are allocated
  require(c.diameter > 0.0, "diameter", c.diameter, "must be > 0");
  require(c.density > 0.0, "density", c.density, "must be > 0 (sphere masses must be positive)");
  require(c.k1 > 0.0, "k1", c.k1, "must be > 0");
  {
    // The time-step rule divides by the contact time √(m/K1): a mass or stiffness that is not
    // a finite positive number would give dt = 0 or inf, which the user never set.
    const double mass = c.density * std::numbers::pi * c.diameter * c.diameter * c.diameter / 6.0;
    const double contact = std::sqrt(mass / c.k1);  // the reduced mass m1 m2/(m1 + m2) needs m^2 finite too
    if (!(std::isfinite(mass * mass) && mass * mass > 0.0 && std::isfinite(contact) && contact > 0.0))
      throw InvalidArgument("density = " + format_double(c.density) + " g/cm^3, diameter = " + format_double(c.diameter) +
                            " cm, k1 = " + format_double(c.k1) + " dyn/cm: the sphere mass " + format_double(mass) +
                            " g: the contact time of the time-step rule needs m^2 and sqrt(m/k1) finite and > 0 (units cm, g, s)");
  }
  require(c.restitution > 0.0 && c.restitution < 1.0, "restitution", c.restitution,
          "must be in (0, 1), i.e. K2 = K1/e^2 > K1");
  require(c.gravity >= 0.0, "gravity", c.gravity, "must be >= 0");
  require(c.amplitude >= 0.0, "amplitude", c.amplitude, "must be >= 0");
  require(c.tap_duration > 0.0, "tap_duration", c.tap_duration, "must be > 0");
  require(c.tap_start >= 0.0, "tap_start", c.tap_start, "a tap must not start before t = 0");
  if (c.n_taps < 0) throw InvalidArgument("n_taps = " + std::to_string(c.n_taps) + "; must be >= 0");
  require(c.initial_gap >= 0.0, "initial_gap", c.initial_gap, "initial positions would overlap; must be >= 0");
  Floor f;
  f.motion = parse_floor_motion(c.floor, "floor");
  f.amplitude = c.amplitude;
  f.duration = c.tap_duration;
  f.start = c.tap_start;
  f.frequency = c.frequency;
  f.n_taps = c.n_taps;
  if (f.motion == FloorMotion::periodic || f.motion == FloorMotion::vibration)
    require(c.frequency > 0.0, "frequency", c.frequency, "must be > 0");
  if (f.motion == FloorMotion::periodic)
    require(c.tap_duration * c.frequency <= 1.0, "tap_duration", c.tap_duration, "must be <= 1/frequency");
  DemSetup s;
  s.params = identical_spheres(c.n_spheres, c.diameter, c.density, c.k1, c.restitution, c.gravity, f);
  validate(s.params);
  s.y0 = resting_positions(s.params, c.initial_gap);
  s.v0.assign(s.y0.size(), 0.0);
  RunOptions& o = s.options;
  o.duration = c.duration;
  o.dt = c.dt;
  o.steps_per_contact = c.steps_per_contact;
  o.max_overlap_fraction = c.max_overlap_fraction;
  o.trial_duration = c.trial_duration;
  o.output_interval = c.output_interval;
  o.record_samples = c.write_com || c.write_energy;
  o.record_trajectories = c.write_trajectories;
  o.record_taps = c.write_taps;
  o.sections.min_flight = c.min_flight;
  require(std::isfinite(c.min_flight) && c.min_flight >= 0.0, "min_flight", c.min_flight, "must be >= 0 (s)");
  require(c.duration > 0.0, "duration", c.duration, "must be > 0");
  require(c.dt >= 0.0, "dt", c.dt, "must be >= 0 (0: automatic)");
  require(c.output_interval > 0.0, "output_interval", c.output_interval, "must be > 0");
  validate(o);
  return s;
}

}  // namespace tapdyn::dem
