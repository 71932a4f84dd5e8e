// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the column writers (DEM, BSR, compare, Hamiltonian, dimension): one way to write a
// row of numbers, a run of numbered columns, a list of numbers or a DEM case into a provenance
// block, and to create an output directory (private to lib/app).
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "tapdyn/app/report.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/output_set.hpp"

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

/// Adds `key = value` for each pair (numbers as format_double writes them).
inline void add_numbers(Provenance& p, std::initializer_list<std::pair<const char*, double>> entries) {
  for (const auto& [key, value] : entries) p.add(key, value);
}

/// Creates `dir` and its parents if missing; IoError naming it otherwise.
inline void create_output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create output directory '" + dir + "': " + ec.message());
}

/// Creates `dir`, writes a run's files through one OutputSet of `family` (`write(set)`), commits
/// it and records the paths in `report`; then, if `plot`, draws the pictures (`draw()` returns
/// their paths) from the committed files.
template <class Write, class Draw>
void write_set(RunReport& report, const std::string& dir, const std::vector<std::string>& family, Write&& write,
               bool plot, Draw&& draw) {
  create_output_directory(dir);
  OutputSet set(dir, family);
  write(set);
  set.commit();
  report.written = set.paths();
  if (plot)
    for (const auto& png : draw()) report.written.push_back(png);
}

/// The physics a DEM case shares with the BSR solvers' parameters (BsrParams, lagrangian::Params).
template <class P>
void copy_case_physics(const dem::DemCase& c, P& p) {
  p.diameter = c.diameter;
  p.density = c.density;
  p.k1 = c.k1;
  p.restitution = c.restitution;
  p.gravity = c.gravity;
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
