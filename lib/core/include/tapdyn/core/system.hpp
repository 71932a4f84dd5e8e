// SPDX-License-Identifier: MIT
#pragma once
/// One catalogue for every kind of system (maps, flows, simulated columns, Hamiltonian
/// systems): parameter descriptors, the system's descriptor, and a registry that systems join
/// by one registration next to their definition, at static-initialisation time or at run time
/// (user systems read from files). See docs/design.md "The catalogue".
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "tapdyn/core/spec.hpp"

namespace tapdyn {

struct Provenance;

/// A parameter's name, default, allowed interval, units and meaning.
struct ParameterInfo {
  std::string name;
  double default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();  ///< lower bound of the allowed interval
  double max = std::numeric_limits<double>::infinity();   ///< upper bound of the allowed interval
  bool min_open = false;    ///< true if the lower bound itself is excluded
  bool max_open = false;    ///< true if the upper bound itself is excluded
  std::string units;        ///< "1" for dimensionless
  std::string help;

  /// True if v is finite and inside the interval.
  bool allows(double v) const;
  /// The interval in mathematical notation, e.g. "(0, 1]".
  std::string interval() const;
};

/// A parameter's descriptor without its default: the default is the field's value in a
/// default-constructed system, so it is written once, in the system's definition.
struct ParameterSpec {
  const char* name;
  double min;
  double max;
  bool min_open;
  bool max_open;
  const char* units;  ///< "1" for dimensionless
  const char* help;
};

/// Descriptors of the parameters of a default-constructed `S`, in the order its static
/// `visit_parameters(s, v)` lists them (v(const ParameterSpec&, double& field)).
template <class S>
std::vector<ParameterInfo> parameter_infos() {
  S s{};
  std::vector<ParameterInfo> out;
  S::visit_parameters(s, [&](const ParameterSpec& p, double& field) {
    out.push_back(ParameterInfo{p.name, field, p.min, p.max, p.min_open, p.max_open, p.units, p.help});
  });
  return out;
}

/// What kind of system an entry is; each kind has its own `make` (maps::make_map, ...).
enum class SystemKind {
  map,         ///< discrete-time map x' = F(x)
  flow,        ///< vector field dx/dt = f(x, t)
  simulation,  ///< a simulated column stepped tap to tap (DEM, BSR)
  hamiltonian  ///< Hamiltonian N-body system (vortices, magnets)
};
std::string_view to_string(SystemKind k);

/// The descriptor of one system: what it is, where it comes from, its variables and
/// parameters with units, and the defaults the command line uses.
struct SystemInfo {
  std::string name{};                     ///< catalogue name, e.g. "com-map"
  SystemKind kind = SystemKind::map;
  std::string description{};              ///< one line: what it models and the formula
  std::string source{};                   ///< reference
  std::vector<std::string> variables{};   ///< state variable names
  std::vector<ParameterInfo> parameters{};  ///< the system's own fields
  /// Alternative physical parameters that determine the fields (com-map); giving any of
  /// them converts all of them (defaults for the rest).
  std::vector<ParameterInfo> physical{};
  std::vector<double> default_ic{};       ///< initial condition used when none is given
  std::vector<std::string> variable_units{};  ///< units per variable (run-time systems; empty: not given)
  std::vector<double> ic_low{}, ic_high{};  ///< box for random initial conditions (maps)
  bool constant_det = false;              ///< maps: det J is constant, λ1 + … + λd = ln|det J|
  int plot_variable = 0;                  ///< maps: index of the variable drawn in orbit diagrams
  bool forced = false;                    ///< flows: periodically forced (period forcing_period)
  std::string forcing_period = "2 pi/omega";  ///< flows, if forced: the period in words (run-time systems: the file's)
  std::string divergence{};               ///< flows: div f if constant ("" otherwise)
  std::string origin = "built-in";        ///< "built-in", or the file a run-time system came from
  std::string origin_hash = "";           ///< run-time systems: hash of the file's bytes (FNV-1a-64, hex)

  /// The own or physical parameter called `name`, or nullptr.
  const ParameterInfo* find_parameter(std::string_view name) const;
  /// Own parameter names, then physical ones, comma-separated (for messages).
  std::string parameter_names() const;
  /// Throws InvalidArgument "<system> parameter <p> = <v>; must be in <interval> (<help>)".
  void check_value(const ParameterInfo& p, double v) const;
  /// The value of assignment `a` to parameter `p` in p's declared unit (a unit written with the
  /// value is converted, one of another dimension refused: core/units.hpp), checked by check_value.
  double bound_value(const ParameterInfo& p, const Assignment& a) const;
  /// The one initial-condition check: throws InvalidArgument "<what> has N value(s); system
  /// <name> needs D (x,y,…)" unless `ic` has one value per state variable, each finite.
  void check_ic(std::span<const double> ic, std::string_view what = "initial condition") const;
};

/// Adds the provenance line "system = …" for `info` (maps: "name (source)", others: name).
void add_system_line(const SystemInfo& info, Provenance& p);
/// Adds the provenance line "<prefix><name> = <value>[ <unit>]" of an assignment as typed.
void add_assignment_line(const Assignment& a, Provenance& p, std::string_view prefix = "set ");

/// The registry of every system, in registration order within each kind. Built-in systems
/// register when their module's catalogue is first used; run-time systems (files) register
/// through `add`. Thread-safe for concurrent lookups after registration.
class SystemRegistry {
 public:
  /// The process-wide registry.
  static SystemRegistry& instance();

  /// Registers `info`; throws InvalidArgument if the name is taken by another system.
  /// Returns the stored descriptor (its address is stable for the life of the process).
  const SystemInfo& add(SystemInfo info);
  /// The entry called `name` or nullptr.
  const SystemInfo* lookup(std::string_view name) const;
  /// The entry called `name`; throws InvalidArgument "unknown system 'x'; known: …" (with
  /// the nearest name when one is close).
  const SystemInfo& find(std::string_view name) const;
  /// Every entry of `kind`, in registration order.
  std::vector<const SystemInfo*> list(SystemKind kind) const;
  /// Every entry, grouped by kind (maps, flows, simulations, Hamiltonian), then registration order.
  std::vector<const SystemInfo*> list() const;

 private:
  SystemRegistry() = default;
  struct Impl;
  std::shared_ptr<Impl> impl() const;
};

/// Registers `describe()` of every alternative of the std::variant `Variant` (a module's
/// built-in systems, e.g. maps::AnyMap), in order; returns the stored entries in that order.
/// Only the first `N` when given (the later alternatives hold run-time systems, registered
/// with their files: core/runtime_system.hpp).
template <class Variant, std::size_t N = std::variant_size_v<Variant>>
std::vector<const SystemInfo*> register_alternatives() {
  return []<std::size_t... I>(std::index_sequence<I...>) {
    std::vector<const SystemInfo*> out;
    (out.push_back(&SystemRegistry::instance().add(std::variant_alternative_t<I, Variant>::describe())), ...);
    return out;
  }(std::make_index_sequence<N>{});
}

/// The name in `known` nearest to `word` by edit distance when it is close (at most a third
/// of its letters off), else "". For "did you mean" hints.
std::string nearest_name(std::string_view word, std::span<const std::string> known);

}  // namespace tapdyn
