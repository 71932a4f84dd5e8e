// SPDX-License-Identifier: MIT
#pragma once
/// The map catalogue: construction by name from `NAME=VALUE` overrides, parameters and
/// dimensions of a map held in AnyMap. Dispatch is one std::visit, outside hot loops.
/// Adding a map: its header (the map with `describe()` and `visit_parameters`) and its type
/// in AnyMap below; nothing else (docs/design.md "Add a map").
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tapdyn/core/spec.hpp"
#include "tapdyn/maps/bouncing_ball.hpp"
#include "tapdyn/maps/com_map.hpp"
#include "tapdyn/maps/delayed_logistic.hpp"
#include "tapdyn/maps/henon.hpp"
#include "tapdyn/maps/holmes.hpp"
#include "tapdyn/maps/ikeda.hpp"
#include "tapdyn/maps/logistic.hpp"
#include "tapdyn/maps/lozi.hpp"
#include "tapdyn/maps/runtime_map.hpp"
#include "tapdyn/maps/standard.hpp"
#include "tapdyn/maps/tapped_ball.hpp"
#include "tapdyn/maps/tapped_ball.hpp"

namespace tapdyn::maps {

/// Every built-in map, in catalogue order: the one registration of a map; then the maps
/// defined at run time (equation files, RuntimeMap<D>) of dimension 1 to 3.
using AnyMap = std::variant<ComMap, HolmesMap, BouncingBallMap, StandardMap, LogisticMap,
                            HenonMap, LoziMap, IkedaMap, DelayedLogisticMap, TappedBallMap,
                            TappedBallTwoRestitutionMap,
                            RuntimeMap<1>, RuntimeMap<2>, RuntimeMap<3>>;
/// Number of built-in alternatives (the first ones of AnyMap).
inline constexpr std::size_t builtin_map_count = 11;
/// Largest dimension of a run-time map.
inline constexpr int max_runtime_map_dimension = 3;

/// The catalogue entry of a map is its `describe()` (tapdyn::SystemInfo, lib/core/system.hpp);
/// the built-in maps join the process-wide SystemRegistry (kind SystemKind::map) in AnyMap's
/// order when this module is loaded.

/// The built-in maps' entries, in the order of AnyMap's alternatives (stored in the registry).
std::span<const SystemInfo* const> map_catalogue();

/// The entry called `name` (built-in or registered at run time); throws InvalidArgument
/// "unknown system 'x'; known: …".
const SystemInfo& find_map(std::string_view name);

/// Pointer to the field of `m` holding parameter `name` (own parameters only), or nullptr.
double* parameter_field(AnyMap& m, std::string_view name);

/// Entry of the map held by `m`.
const SystemInfo& info(const AnyMap& m);

/// Builds map `name` with defaults, then applies `sets` (each name a parameter or, for
/// com-map, a physical parameter; the two kinds may not be mixed). Every value is checked
/// against its interval: throws InvalidArgument naming the value and the interval.
AnyMap make_map(std::string_view name, std::span<const Assignment> sets = {});

/// Current parameter values of `m` (the map's own fields), in catalogue order.
std::vector<Assignment> parameters(const AnyMap& m);

/// True if `name` is a parameter (own or physical) of map entry `entry`.
bool has_parameter(const SystemInfo& entry, std::string_view name);

/// Dimension of the state of `m`.
int dimension(const AnyMap& m);

}  // namespace tapdyn::maps
