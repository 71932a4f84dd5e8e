// SPDX-License-Identifier: MIT
#pragma once
// Shared checks every map must pass (run over maps::AnyMap in tests/maps/conformance_test.cpp).
#include <optional>
#include <tuple>
#include <utility>
#include <variant>
#include <random>
#include <stdexcept>

#include "tapdyn/core/jacobian.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::testing {

/// The first N alternatives of a variant as a std::tuple type list (Catch2's TEMPLATE_LIST_TEST_CASE):
/// the built-in systems of AnyMap/AnyFlow, without the run-time (equation-file) alternatives,
/// which have nothing to evaluate until a file is loaded.
template <class V, class Seq>
struct first_alternatives;
template <class V, std::size_t... I>
struct first_alternatives<V, std::index_sequence<I...>> {
  using type = std::tuple<std::variant_alternative_t<I, V>...>;
};
using BuiltinMaps = first_alternatives<maps::AnyMap, std::make_index_sequence<maps::builtin_map_count>>::type;

/// A random state where the map is smooth (away from switching lines and kinks) and
/// defined (the bouncing ball takes off), drawn from a box around the default IC.
template <class M>
bool smooth_at(const M&, const state_t<M>&) { return true; }
inline bool smooth_at(const maps::ComMap& m, const maps::ComMap::State& x) {
  const double th = wrap(x(0) + x(1), m.period);
  return std::abs(th - std::numbers::pi) > 1e-3 && th > 1e-3 && m.period - th > 1e-3;
}
inline bool smooth_at(const maps::LoziMap&, const maps::LoziMap::State& x) { return std::abs(x(0)) > 1e-3; }
inline bool smooth_at(const maps::BouncingBallMap& m, const maps::BouncingBallMap::State& x) {
  // Take-off with a clear relative velocity, and an impact that is not near-grazing.
  if (x(1) - m.big_gamma * std::cos(x(0)) < 0.1) return false;
  const double d = m.flight_time(x(0), x(1));
  return std::isfinite(d) && (x(1) - d - m.big_gamma * std::cos(x(0) + d)) < -0.1;
}

/// Closed-form det J of the maps whose determinant is constant (std::nullopt otherwise).
template <class M>
std::optional<double> expected_det(const M&) { return std::nullopt; }
inline std::optional<double> expected_det(const maps::ComMap& m) { return m.rho; }
inline std::optional<double> expected_det(const maps::HolmesMap& m) { return m.alpha; }
inline std::optional<double> expected_det(const maps::StandardMap&) { return 1.0; }
inline std::optional<double> expected_det(const maps::HenonMap& m) { return -m.b; }
inline std::optional<double> expected_det(const maps::LoziMap& m) { return -m.b; }
inline std::optional<double> expected_det(const maps::IkedaMap& m) { return m.u * m.u; }

template <class M>
state_t<M> random_state(const M& m, std::mt19937_64& rng) {
  const SystemInfo& entry = maps::info(maps::AnyMap(m));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    state_t<M> x;
    for (int i = 0; i < x.size(); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      x(i) = entry.ic_low[ui] + u(rng) * (entry.ic_high[ui] - entry.ic_low[ui]);
    }
    if (smooth_at(m, x)) return x;
  }
  throw std::runtime_error("no smooth random state found");
}

}  // namespace tapdyn::testing
