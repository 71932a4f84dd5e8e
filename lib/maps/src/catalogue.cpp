// SPDX-License-Identifier: MIT
#include "tapdyn/maps/catalogue.hpp"

#include <cmath>
#include <concepts>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/runtime_system.hpp"

namespace tapdyn::maps {

namespace {

/// A map with alternative physical parameters (com-map): `Physical`, `visit_physical`,
/// `from_physical`.
template <class M>
inline constexpr bool is_runtime = false;
template <int D>
inline constexpr bool is_runtime<RuntimeMap<D>> = true;
// The built-in alternatives come first, then the run-time ones: keep builtin_map_count in step.
static_assert(!is_runtime<std::variant_alternative_t<builtin_map_count - 1, AnyMap>> &&
              is_runtime<std::variant_alternative_t<builtin_map_count, AnyMap>>);

template <class M>
concept has_physical = requires(typename M::Physical p) { M::from_physical(p); };


const std::vector<const SystemInfo*>& entries() {
  static const std::vector<const SystemInfo*> e = register_alternatives<AnyMap, builtin_map_count>();
  return e;
}

// Registered when the module is loaded, so SystemRegistry lookups by name see the maps
// before any maps function has been called.
[[maybe_unused]] const bool registered = !entries().empty();

template <std::size_t I = 0>
AnyMap default_by_index(std::size_t i) {
  if constexpr (I < builtin_map_count) {
    if (i == I) return AnyMap(std::in_place_index<I>);
    return default_by_index<I + 1>(i);
  } else {
    TAPDYN_ASSERT(false);
    return AnyMap{};
  }
}

std::string known_names() {
  std::string s;
  for (const SystemInfo* e : entries()) s += (s.empty() ? "" : ", ") + e->name;
  return s;
}

const ParameterInfo* find_in(const std::vector<ParameterInfo>& list, std::string_view name) {
  for (const auto& p : list)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

std::span<const SystemInfo* const> map_catalogue() { return entries(); }

const SystemInfo& find_map(std::string_view name) {
  std::vector<std::string> names;
  for (const SystemInfo* e : entries()) {
    if (e->name == name) return *e;
    names.push_back(e->name);
  }
  const SystemInfo* other = SystemRegistry::instance().lookup(name);
  if (other != nullptr && other->kind == SystemKind::map && runtime_system(*other) != nullptr) return *other;
  if (other != nullptr)
    throw InvalidArgument("system '" + std::string(name) + "' is a " + std::string(to_string(other->kind)) +
                          ", not a map; maps: " + known_names());
  const std::string near = nearest_name(name, names);
  throw InvalidArgument("unknown system '" + std::string(name) + "'" +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; known: " + known_names());
}

const SystemInfo& info(const AnyMap& m) {
  return std::visit([&](const auto& mm) -> const SystemInfo& {
    if constexpr (is_runtime<std::decay_t<decltype(mm)>>) return mm.info();
    else return *entries()[m.index()];
  }, m);
}

bool has_parameter(const SystemInfo& entry, std::string_view name) { return entry.find_parameter(name) != nullptr; }

AnyMap make_map(std::string_view name, std::span<const Assignment> sets) {
  const SystemInfo& entry = find_map(name);
  AnyMap m;
  if (const auto sys = runtime_system(entry)) {
    switch (sys->dimension()) {
      case 1: m = RuntimeMap<1>(sys, &entry); break;
      case 2: m = RuntimeMap<2>(sys, &entry); break;
      case 3: m = RuntimeMap<3>(sys, &entry); break;
      default:
        throw InvalidArgument("system " + entry.name + " (" + entry.origin + ") has " + std::to_string(sys->dimension()) +
                              " variables; the command-line tools take run-time maps of 1 to " +
                              std::to_string(max_runtime_map_dimension) + " variables");
    }
  } else {
    std::size_t index = 0;
    while (entries()[index] != &entry) ++index;
    m = default_by_index(index);
  }
  bool any_own = false, any_physical = false;
  std::string own_name, physical_name;
  for (const auto& a : sets) {
    if (find_in(entry.parameters, a.name)) {
      any_own = true;
      own_name = a.name;
    } else if (find_in(entry.physical, a.name)) {
      any_physical = true;
      physical_name = a.name;
    } else {
      throw InvalidArgument("unknown parameter '" + a.name + "' of system " + entry.name +
                            "; known: " + entry.parameter_names());
    }
  }
  if (any_own && any_physical) {
    std::string own, phys;
    for (const auto& p : entry.parameters) own += (own.empty() ? "" : ", ") + p.name;
    for (const auto& p : entry.physical) phys += (phys.empty() ? "" : ", ") + p.name;
    throw InvalidArgument("system " + entry.name + ": physical parameter '" + physical_name +
                          "' cannot be combined with map parameter '" + own_name + "'; give either the map's (" +
                          own + ") or the physical (" + phys + ")");
  }
  std::visit([&](auto& mm) {
    using M = std::decay_t<decltype(mm)>;
    if (any_physical) {
      if constexpr (has_physical<M>) {
        typename M::Physical tp{};
        M::visit_physical(tp, [&](const ParameterSpec& spec, double& field) {
          for (const auto& a : sets)
            if (a.name == spec.name) {
              field = entry.bound_value(*find_in(entry.physical, a.name), a);
            }
        });
        mm = M::from_physical(tp);
        // The derived map parameters must be valid too (e.g. rho in (0, 1]).
        std::size_t i = 0;
        M::visit_parameters(mm, [&](const ParameterSpec&, double& field) { entry.check_value(entry.parameters[i++], field); });
      }
      return;
    }
    M::visit_parameters(mm, [&](const ParameterSpec& spec, double& field) {
      for (const auto& a : sets)
        if (a.name == spec.name) {
          field = entry.bound_value(*find_in(entry.parameters, a.name), a);
        }
    });
    // Constraints between parameters (e.g. the tapped ball's T_s >= tau_s), where a map has them.
    if constexpr (requires { mm.check_parameters(); }) mm.check_parameters();
  }, m);
  return m;
}

std::vector<Assignment> parameters(const AnyMap& m) {
  std::vector<Assignment> out;
  AnyMap copy = m;
  std::visit([&](auto& mm) {
    std::decay_t<decltype(mm)>::visit_parameters(mm, [&](const ParameterSpec& spec, double& field) {
      out.push_back({spec.name, field});
    });
  }, copy);
  return out;
}

double* parameter_field(AnyMap& m, std::string_view name) {
  return std::visit([&](auto& mm) -> double* {
    double* found = nullptr;
    std::decay_t<decltype(mm)>::visit_parameters(mm, [&](const ParameterSpec& spec, double& field) {
      if (spec.name == name) found = &field;
    });
    return found;
  }, m);
}

int dimension(const AnyMap& m) {
  return std::visit([](const auto& mm) { return static_cast<int>(std::decay_t<decltype(mm)>::State::RowsAtCompileTime); }, m);
}

}  // namespace tapdyn::maps
