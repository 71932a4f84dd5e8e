// SPDX-License-Identifier: MIT
// The Hamiltonian case reader: typed and strict through RunConfig's field visitor, so a key
// gets the type and range checks its flag gets (setting_error).
#include "tapdyn/hamiltonian/case.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <toml++/toml.h>
#include <type_traits>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::hamiltonian {

namespace {
constexpr const char* particle_keys[] = {"gamma", "x", "y"};

std::string known_keys() {
  std::string s;
  RunConfig c;
  visit_fields(c, [&s](std::string_view name, auto&, const char*) { s += (s.empty() ? "" : ", ") + std::string(name); });
  for (const char* k : particle_keys) s += std::string(", ") + k;
  return s + ", description, kind";
}

std::string where(const std::string& path, const toml::node& node, std::string_view key) {
  std::string w = "case file '" + path + "'";
  if (node.source().begin.line > 0) w += " line " + std::to_string(node.source().begin.line);
  return w + ": key '" + std::string(key) + "'";
}

// The TOML value as the user wrote it, for messages.
std::string shown(const toml::node& node) {
  if (auto s = node.as_string()) return "\"" + s->get() + "\"";
  if (auto i = node.as_integer()) return std::to_string(i->get());
  if (auto d = node.as_floating_point()) return format_double(d->get());
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date or time";
}

// Sets the setting `key` from `node`, requiring the setting's own type; false if no such setting.
bool set_from_node(RunConfig& c, std::string_view key, const toml::node& node, const std::string& path) {
  bool found = false;
  visit_fields(c, [&](std::string_view name, auto& ref, const char*) {
    if (name != key) return;
    found = true;
    using T = std::remove_reference_t<decltype(ref)>;
    auto wrong = [&](const char* allowed) {
      throw InvalidArgument(where(path, node, key) + " = " + shown(node) + "; must be " + allowed);
    };
    if constexpr (std::is_same_v<T, double>) {
      if (auto i = node.as_integer()) ref = static_cast<double>(i->get());
      else if (auto d = node.as_floating_point()) ref = d->get();
      else wrong("a number");
    } else if constexpr (std::is_same_v<T, long long> || std::is_same_v<T, int>) {
      auto i = node.as_integer();
      if (!i) wrong("an integer");
      else if constexpr (std::is_same_v<T, int>) {
        if (i->get() < -1000000 || i->get() > 1000000) wrong("a small integer");
        ref = static_cast<int>(i->get());
      } else {
        ref = i->get();
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto b = node.as_boolean()) ref = b->get();
      else wrong("true or false");
    } else {
      if (auto s = node.as_string()) ref = s->get();
      else wrong("a string");
    }
  });
  return found;
}

std::vector<double> number_array(const toml::node& node, std::string_view key, const std::string& path) {
  const auto* arr = node.as_array();
  if (!arr) throw InvalidArgument(where(path, node, key) + " = " + shown(node) + "; must be an array of numbers");
  std::vector<double> out;
  for (const auto& e : *arr) {
    const auto v = e.value<double>();
    if (!v || !(e.is_integer() || e.is_floating_point()) || !std::isfinite(*v))
      throw InvalidArgument(where(path, node, key) + " holds " + shown(e) + "; must hold finite numbers only");
    out.push_back(*v);
  }
  return out;
}
}  // namespace

CaseFile read_case_file(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw IoError("cannot read case file '" + path + "': it is a directory");
  {
    std::ifstream probe(path);
    if (!probe) throw IoError("cannot read case file '" + path + "'");
  }
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    if (src.begin.line == 0) throw IoError("cannot read case file '" + path + "': " + std::string(e.description()));
    throw InvalidArgument("case file '" + path + "' line " + std::to_string(src.begin.line) + ": " +
                          std::string(e.description()));
  }
  // A case file states its kind: an empty file, or one meant for another solver, is an error.
  const toml::node* kind = t.get("kind");
  if (kind == nullptr)
    throw InvalidArgument("case file '" + path + "': no 'kind' key; a Hamiltonian case starts with kind = \"hamiltonian\"");
  if (kind->value<std::string>() != std::optional<std::string>("hamiltonian"))
    throw InvalidArgument(where(path, *kind, "kind") + " = " + shown(*kind) + "; must be \"hamiltonian\" for hamiltonian and invariants");
  if ((t.contains("gamma") || t.contains("x") || t.contains("y")) && !(t.contains("gamma") && t.contains("x")))
    throw InvalidArgument("case file '" + path + "': no '" + (t.contains("gamma") ? "x" : "gamma") +
                          "' key; gamma and x (and y) define the particles together");
  CaseFile c;
  c.path = path;
  for (const auto& [k, node] : t) {
    const std::string_view key = k.str();
    if (key == "kind") continue;
    if (key == "description") {
      if (!node.is_string())
        throw InvalidArgument(where(path, node, key) + " = " + shown(node) + "; must be a string");
      continue;
    }
    if (key == "gamma") c.gamma = number_array(node, key, path);
    else if (key == "x") c.x = number_array(node, key, path);
    else if (key == "y") c.y = number_array(node, key, path);
    else if (set_from_node(c.settings, key, node, path)) {
      if (auto bad = setting_error(key, c.settings))
        throw InvalidArgument(where(path, node, key) + " = " + shown(node) + "; " + *bad);
      c.keys.emplace(key);
    } else {
      throw InvalidArgument("case file '" + path + "' line " + std::to_string(node.source().begin.line) +
                            ": unknown key '" + std::string(key) + "'; known: " + known_keys());
    }
  }
  return c;
}

}  // namespace tapdyn::hamiltonian
