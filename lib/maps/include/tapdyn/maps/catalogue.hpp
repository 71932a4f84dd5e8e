// SPDX-License-Identifier: MIT
#pragma once
/// The map catalogue: names, variables, parameters with defaults, ranges and units,
/// and construction from `NAME=VALUE` overrides. Dispatch is one std::visit, outside
/// hot loops; adding a map is one entry in the variant and one in catalogue.cpp.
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
#include "tapdyn/maps/standard.hpp"
#include "tapdyn/maps/tapped_ball.hpp"

namespace tapdyn::maps {

/// Every map of the catalogue, in catalogue order.
using AnyMap = std::variant<ComMap, HolmesMap, BouncingBallMap, StandardMap, LogisticMap,
                            HenonMap, LoziMap, IkedaMap, DelayedLogisticMap, TappedBallMap,
                            TappedBallTwoRestitutionMap>;

/// A parameter's name, default, allowed interval, units and meaning.
struct ParameterInfo {
  std::string name;
  double default_value = 0.0;
  double min = -1.0 / 0.0;  ///< lower bound of the allowed interval
  double max = 1.0 / 0.0;   ///< upper bound of the allowed interval
  bool min_open = false;    ///< true if the lower bound itself is excluded
  bool max_open = false;    ///< true if the upper bound itself is excluded
  std::string units;        ///< "1" for dimensionless
  std::string help;

  bool allows(double v) const;
  /// The interval in mathematical notation, e.g. "(0, 1]".
  std::string interval() const;
};

/// Catalogue entry of one map.
struct MapInfo {
  std::string name;                       ///< catalogue name, e.g. "com-map"
  std::string description;                ///< one line: what it models and the formula
  std::string source;                     ///< reference
  std::vector<std::string> variables;     ///< state variable names
  std::vector<ParameterInfo> parameters;  ///< the map's own fields
  /// Alternative physical parameters that determine the map's fields (com-map only);
  /// giving any of them converts all of them (defaults for the rest).
  std::vector<ParameterInfo> physical;
  std::vector<double> default_ic;         ///< initial condition used when none is given
  std::vector<double> ic_low, ic_high;    ///< box for random initial conditions
  bool constant_det = false;              ///< det J is constant: λ1 + … + λd = ln|det J| exactly
  int plot_variable = 0;                  ///< index of the variable drawn in orbit diagrams
};

/// All catalogue entries, in the order of AnyMap's alternatives.
std::span<const MapInfo> map_catalogue();

/// The entry called `name`; throws InvalidArgument "unknown system 'x'; known: …".
const MapInfo& find_map(std::string_view name);

/// Pointer to the field of `m` holding parameter `name` (own parameters only), or nullptr.
double* parameter_field(AnyMap& m, std::string_view name);

/// Entry of the map held by `m`.
const MapInfo& info(const AnyMap& m);

/// Builds map `name` with defaults, then applies `sets` (each name a parameter or, for
/// com-map, a physical parameter; the two kinds may not be mixed). Every value is checked
/// against its interval: throws InvalidArgument naming the value and the interval.
AnyMap make_map(std::string_view name, std::span<const Assignment> sets = {});

/// Current parameter values of `m` (the map's own fields), in catalogue order.
std::vector<Assignment> parameters(const AnyMap& m);

/// True if `name` is a parameter (own or physical) of map entry `entry`.
bool has_parameter(const MapInfo& entry, std::string_view name);

/// Dimension of the state of `m`.
int dimension(const AnyMap& m);

}  // namespace tapdyn::maps
