// SPDX-License-Identifier: MIT
#pragma once
// What every catalogue entry must satisfy, whatever its kind (the maps' and the flows'
// catalogue tests run it over their built-in entries).
#include <span>

#include "support/catch.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn::testing {

/// Each of `entries` is the registry's entry of its name, of kind `kind`, with a description, a
/// source and a default IC of its dimension; `make(name)` builds it with its defaults, and the
/// system built describes itself by that entry (`info`, found by ADL in the kind's namespace),
/// has one state component per variable and the entry's parameters at their default values,
/// each inside its interval.
template <class Make>
void check_catalogue(std::span<const SystemInfo* const> entries, SystemKind kind, Make&& make) {
  for (const SystemInfo* ep : entries) {
    const SystemInfo& e = *ep;
    CAPTURE(e.name);
    CHECK(e.kind == kind);
    CHECK(SystemRegistry::instance().lookup(e.name) == ep);
    CHECK_FALSE(e.description.empty());
    CHECK_FALSE(e.source.empty());
    CHECK(e.default_ic.size() == e.variables.size());
    const auto s = make(e.name);
    CHECK(&info(s) == &e);
    CHECK(dimension(s) == static_cast<int>(e.variables.size()));
    const auto ps = parameters(s);
    REQUIRE(ps.size() == e.parameters.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      CHECK(ps[i].name == e.parameters[i].name);
      CHECK(ps[i].value == e.parameters[i].default_value);
      CHECK(e.parameters[i].allows(ps[i].value));
    }
  }
}

}  // namespace tapdyn::testing
