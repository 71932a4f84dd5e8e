// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn systems`: the catalogue as text, from the SystemRegistry (built-in and run-time
/// systems alike).
#include <string>
#include <string_view>

#include "tapdyn/core/system.hpp"

namespace tapdyn::app {

/// One line per registered system: name, kind, description; then a hint line.
std::string system_list();
/// Variables, default initial condition, parameters with default, interval and units, and
/// the kind's remarks (physical parameters, constant det J, forcing, divergence).
std::string system_description(const SystemInfo& e);
/// The description of the system called `name`; throws InvalidArgument "unknown system …"
/// with the nearest known name.
std::string system_description(std::string_view name);

}  // namespace tapdyn::app
