// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the application layer (private to lib/app).
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app::detail {

/// splitmix64 (Steele, Lea, Flood, OOPSLA 2014): a fixed, platform-independent mixer, so random
/// initial conditions depend only on (seed, indices), never on threads or shards.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The top 53 bits of a 64-bit word as a double in [0, 1).
inline double unit_uniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// A point drawn uniformly from the catalogue entry's initial-condition box, from hash `h`.
template <class State>
State random_in_box(const SystemInfo& entry, std::uint64_t h) {
  State s;
  for (int i = 0; i < s.size(); ++i) {
    h = splitmix64(h);
    const auto ui = static_cast<std::size_t>(i);
    s(i) = entry.ic_low[ui] + unit_uniform(h) * (entry.ic_high[ui] - entry.ic_low[ui]);
  }
  return s;
}

/// A std::vector of numbers as a fixed-size state (sizes checked by SystemInfo::check_ic beforehand).
template <class State>
State to_state(const std::vector<double>& v) {
  State s;
  for (int i = 0; i < s.size(); ++i) s(i) = v[static_cast<std::size_t>(i)];
  return s;
}

/// Adds every field of an options struct (through its visit_fields) to a provenance block.
template <class O>
void describe_options(const std::string& prefix, O opts, Provenance& p) {
  visit_fields(opts, [&](std::string_view name, auto& v, const char*) {
    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) p.add(prefix + std::string(name), v);
    else p.add(prefix + std::string(name), static_cast<long long>(v));
  });
}

}  // namespace tapdyn::app::detail
