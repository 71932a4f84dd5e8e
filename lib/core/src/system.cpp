// SPDX-License-Identifier: MIT
#include "tapdyn/core/system.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/core/units.hpp"

namespace tapdyn {

std::string_view to_string(SystemKind k) {
  switch (k) {
    case SystemKind::map: return "map";
    case SystemKind::flow: return "flow";
    case SystemKind::simulation: return "simulation";
    case SystemKind::hamiltonian: return "hamiltonian";
  }
  return "unknown";
}

bool ParameterInfo::allows(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string ParameterInfo::interval() const {
  auto bound = [](double b) {
    if (std::isinf(b)) return std::string(b < 0 ? "-inf" : "inf");
    return format_double(b);
  };
  return std::string(min_open || std::isinf(min) ? "(" : "[") + bound(min) + ", " + bound(max) +
         (max_open || std::isinf(max) ? ")" : "]");
}

const ParameterInfo* SystemInfo::find_parameter(std::string_view n) const {
  for (const auto& p : parameters)
    if (p.name == n) return &p;
  for (const auto& p : physical)
    if (p.name == n) return &p;
  return nullptr;
}

std::string SystemInfo::parameter_names() const {
  std::string s;
  for (const auto& p : parameters) s += (s.empty() ? "" : ", ") + p.name;
  for (const auto& p : physical) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

void SystemInfo::check_value(const ParameterInfo& p, double v) const {
  if (!p.allows(v)) {
    throw InvalidArgument(name + " parameter " + p.name + " = " + format_double(v) + "; must be in " +
                          p.interval() + " (" + p.help + ")");
  }
}

double SystemInfo::bound_value(const ParameterInfo& p, const Assignment& a) const {
  const double v = convert_unit(a.value, a.unit, p.units, name + " parameter " + p.name);
  check_value(p, v);
  return v;
}

void SystemInfo::check_ic(std::span<const double> ic, std::string_view what) const {
  if (ic.size() != variables.size()) {
    std::string vars;
    for (const auto& v : variables) vars += (vars.empty() ? "" : ",") + v;
    throw InvalidArgument(std::string(what) + " has " + std::to_string(ic.size()) + " value(s); system " + name +
                          " needs " + std::to_string(variables.size()) + " (" + vars + ")");
  }
  for (std::size_t i = 0; i < ic.size(); ++i)
    if (!std::isfinite(ic[i]))
      throw InvalidArgument(std::string(what) + " " + variables[i] + " = " + format_double(ic[i]) +
                            "; must be finite");
}

void add_assignment_line(const Assignment& a, Provenance& p, std::string_view prefix) {
  if (a.unit.empty()) p.add(std::string(prefix) + a.name, a.value);
  else p.add(std::string(prefix) + a.name, format_double(a.value) + " " + a.unit);
}

void add_system_line(const SystemInfo& info, Provenance& p) {
  // Map files have always carried the reference on this line; flow files name the flow only
  // (their references are in the method lines). Kept so that files stay byte-identical.
  if (info.kind == SystemKind::map) p.add("system", info.name + " (" + info.source + ")");
  else p.add("system", info.name);
  // A run-time system is reproduced from its file: the path and the hash of its bytes.
  if (info.origin != "built-in") p.add("system_file", info.origin + " (FNV-1a-64 " + info.origin_hash + ")");
}

struct SystemRegistry::Impl {
  mutable std::mutex mutex;
  std::deque<SystemInfo> entries;  // a deque keeps addresses stable as entries are added
};

std::shared_ptr<SystemRegistry::Impl> SystemRegistry::impl() const {
  // Function-local static: constructed on first use, so registration from other modules'
  // static initialisers is safe whatever their order.
  static const std::shared_ptr<Impl> p = std::make_shared<Impl>();
  return p;
}

SystemRegistry& SystemRegistry::instance() {
  static SystemRegistry r;
  return r;
}

const SystemInfo& SystemRegistry::add(SystemInfo info) {
  auto d = impl();
  std::lock_guard lock(d->mutex);
  for (const auto& e : d->entries)
    if (e.name == info.name)
      throw InvalidArgument("system name '" + info.name + "' (" + info.origin + ") is already taken by the " +
                            std::string(to_string(e.kind)) + " from " + e.origin);
  if (info.ic_low.empty() && !info.default_ic.empty()) {
    info.ic_low = info.default_ic;
    info.ic_high = info.default_ic;
  }
  d->entries.push_back(std::move(info));
  return d->entries.back();
}

const SystemInfo* SystemRegistry::lookup(std::string_view name) const {
  auto d = impl();
  std::lock_guard lock(d->mutex);
  for (const auto& e : d->entries)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<const SystemInfo*> SystemRegistry::list(SystemKind kind) const {
  auto d = impl();
  std::lock_guard lock(d->mutex);
  std::vector<const SystemInfo*> out;
  for (const auto& e : d->entries)
    if (e.kind == kind) out.push_back(&e);
  return out;
}

std::vector<const SystemInfo*> SystemRegistry::list() const {
  std::vector<const SystemInfo*> out;
  for (SystemKind k : {SystemKind::map, SystemKind::flow, SystemKind::simulation, SystemKind::hamiltonian})
    for (const SystemInfo* e : list(k)) out.push_back(e);
  return out;
}

const SystemInfo& SystemRegistry::find(std::string_view name) const {
  if (const SystemInfo* e = lookup(name)) return *e;
  std::vector<std::string> names;
  std::string known;
  for (const SystemInfo* e : list()) {
    names.push_back(e->name);
    known += (known.empty() ? "" : ", ") + e->name;
  }
  const std::string near = nearest_name(name, names);
  throw InvalidArgument("unknown system '" + std::string(name) + "'" +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; known: " + known);
}

std::string nearest_name(std::string_view word, std::span<const std::string> known) {
  // Levenshtein distance, O(|a||b|): names are short.
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& k : known) {
    const std::size_t d = distance(word, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

}  // namespace tapdyn
