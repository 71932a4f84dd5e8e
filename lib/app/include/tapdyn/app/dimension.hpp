// SPDX-License-Identifier: MIT
#pragma once
/// The `tapdyn dimension` job: points from a data file, the C(r) table, its report and picture.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::app {

/// Points of a whitespace table: `#` lines before the first data row are the header and
/// the last of them names the columns (a tapdyn data file); `columns` ("x,y") picks columns
/// by those names, or by 1-based number when the file has no names. Empty `columns`: every
/// column except tapdyn's index and time columns (t, direction, ic, n, crossing). Blank lines
/// are skipped (blocks of several orbits are pooled). `used` receives the chosen names.
/// Throws InvalidArgument for a ragged table, no rows, unknown or no columns; IoError if unreadable.
std::vector<Eigen::VectorXd> read_points(const std::string& path, const std::string& columns,
                                         std::vector<std::string>& used);

/// Bytes `dimension` holds at its peak for `points` points of dimension `dim`: the points as
/// they are produced (a fixed-size state and a VectorXd copy each), the point list handed to
/// correlation_dimension and its kd-tree (an index record and about one tree node per point,
/// CGAL's Kd_tree with buckets of 10). For require_memory before the run.
double dimension_memory(long long points, int dim);

/// Writes the C(r) table (columns r, C, pairs, fitted) with `prov` (the source already
/// described) plus the options, the point count, the status and, if ok, D2 and its window.
void write_dimension_table(const analysis::CorrelationDimensionResult& r,
                           const analysis::CorrelationDimensionOptions& o, std::size_t n_points,
                           const std::vector<std::string>& used, Provenance prov, AtomicFile& out);

/// One line: "D2 = … +- … (N points in x,y; fit over r = a .. b, k radii, local-slope spread s)".
std::string dimension_report(const analysis::CorrelationDimensionResult& r,
                             const analysis::CorrelationDimensionOptions& o, std::size_t n_points,
                             const std::vector<std::string>& used);

/// log–log picture of C(r) from the table file `data`, the fitted window and the fitted line.
void plot_correlation_sum(const std::string& data, const std::string& png, const std::string& source,
                          const analysis::CorrelationDimensionResult& r);

}  // namespace tapdyn::app
