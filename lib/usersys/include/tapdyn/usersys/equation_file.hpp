// SPDX-License-Identifier: MIT
#pragma once
/// User systems as data: the description read from a TOML equation file or an XPPAUT `.ode`
/// file (docs/user-systems.md gives both formats), checked and resolved, before any
/// derivative or code is made from it.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/core/system.hpp"
#include "tapdyn/usersys/expression.hpp"

namespace tapdyn::usersys {

/// Whether the equations give the next state (a map) or its time derivative (a flow).
enum class SystemKind { map, flow };
std::string_view to_string(SystemKind k);

/// A state variable with its domain.
struct VariableSpec {
  std::string name;
  std::string units = "1";
  double initial = 0.0;       ///< default initial condition
  NodePtr period;             ///< circle variable: period (an expression in the parameters), else null
  NodePtr offset;             ///< lower end of the circle: x is reduced to [offset, offset + period)
  double box_low = 0.0;       ///< box for random initial conditions (default: initial ± 1)
  double box_high = 0.0;
  SourcePos pos;
};

/// The checked description of a user system: every expression resolved to slots.
struct SystemSpec {
  SystemKind kind = SystemKind::map;
  std::string name;         ///< checked identifier-like name (letters, digits, '-', '_')
  std::string description;  ///< one line
  std::string reference;    ///< where the equations come from
  std::string file;         ///< the file it was read from (for messages and provenance)
  std::string format;       ///< "toml" or "ode"
  std::vector<VariableSpec> variables;
  std::vector<ParameterInfo> parameters;
  std::vector<std::string> aux_names;  ///< intermediates, in evaluation (dependency) order
  std::vector<NodePtr> aux;            ///< their expressions (may use earlier aux)
  std::vector<NodePtr> equations;      ///< per variable: the image (map) or derivative (flow)
  NodePtr forcing_period;              ///< flows: period of the forcing in t (null if autonomous)
  std::string forcing_period_text;     ///< as written in the file (`systems` shows it)
  int plot_variable = 0;               ///< variable drawn in orbit diagrams
  std::vector<std::string> notes;      ///< what was read but ignored (e.g. XPPAUT @ options)
  std::string content_hash;            ///< hex FNV-1a-64 hash of the file's bytes
};

/// Reads a TOML equation file (extension .toml) or an XPPAUT file (.ode) and checks it:
/// syntax (file:line:column and what was expected), unknown symbols, undefined variables,
/// duplicate names, aux cycles, defaults outside their intervals, and divisions by an
/// expression of the parameters alone that is zero at the defaults. Throws InvalidArgument
/// (one line) on any of these, IoError if the file cannot be read.
SystemSpec load_system_file(const std::filesystem::path& path);

/// The same from text (`file` names it in messages; `format` is "toml" or "ode").
SystemSpec parse_system_text(std::string_view text, std::string_view file, std::string_view format);

/// Values of the parameters at their defaults, in order.
std::vector<double> default_parameters(const SystemSpec& s);

/// Checks a full parameter vector: each value inside its interval, and every division by an
/// expression of the parameters alone nonzero. Throws InvalidArgument naming the parameter.
void check_parameters(const SystemSpec& s, const std::vector<double>& p);

/// FNV-1a 64-bit hash of the bytes (core's fnv1a) as 16 hex digits: the content hash of an
/// equation file and the key of its compiled code in the cache (not a security hash: the cached
/// object is also checked against the full source text).
std::string fnv1a_hex(std::string_view bytes);

}  // namespace tapdyn::usersys
