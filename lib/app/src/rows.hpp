// SPDX-License-Identifier: MIT
#pragma once
// Row and header helpers of the column writers (DEM, BSR, compare): one way to write a row of
// numbers, a run of numbered columns and a DEM case into a provenance block (private to lib/app).
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::app::detail {

/// Appends `values`, space-separated, and a newline.
inline void append_row(std::string& out, std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) out += ' ';
    append_double(out, v);
    first = false;
  }
  out += '\n';
}

/// Appends " v" for each of the `n` values at `v` (the rest of a row after its first columns).
inline void append_values(std::string& out, const double* v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    out += ' ';
    append_double(out, v[k]);
  }
}

/// Appends the column names prefix1..prefixN ("y_1", "y_2", ...).
inline void numbered_columns(std::vector<std::string>& cols, const std::string& prefix, std::size_t n) {
  for (std::size_t k = 1; k <= n; ++k) cols.push_back(prefix + std::to_string(k));
}

/// Adds every key of a DEM case (after its overrides) as `prefix + key = value`, except `skip`.
inline void describe_case(const dem::DemCase& c, Provenance& p, const std::string& prefix = "",
                          std::string_view skip = {}) {
  dem::DemCase copy = c;
  dem::visit_fields(copy, [&](std::string_view name, auto& ref, const char*) {
    using T = std::remove_reference_t<decltype(ref)>;
    if (!skip.empty() && name == skip) return;
    if constexpr (std::is_same_v<T, std::string>) p.add(prefix + std::string(name), ref);
    else if constexpr (std::is_same_v<T, bool>) p.add(prefix + std::string(name), std::string(ref ? "true" : "false"));
    else p.add(prefix + std::string(name), ref);
  });
}

}  // namespace tapdyn::app::detail
