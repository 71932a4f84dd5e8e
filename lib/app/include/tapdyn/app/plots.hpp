// SPDX-License-Identifier: MIT
#pragma once
/// gnuplot pictures for the subcommands' data files.
#include <string>
#include <vector>

#include "tapdyn/core/spec.hpp"

namespace tapdyn::app {

/// Orbit diagram (column `var` against column 1) from a sweep points file; with
/// `lambda_column` > 0 a second panel shows the leading exponent with its zero line.
void plot_orbit_diagram(const std::string& data, const std::string& png, const std::string& title,
                        const std::string& param_label, const std::string& var_label, int var_column,
                        int lambda_column);

/// Phase portrait (x against y columns) of an orbit file, one colour per initial condition.
void plot_phase_portrait(const std::string& data, const std::string& png, const std::string& title,
                         const std::string& x_label, const std::string& y_label, int x_column,
                         int y_column, int ic_column);

/// Heat maps of the leading exponent and of the period from a scan2d file.
/// Cells are boxes of the (linear) grid spacing; the colour range is ±max|λ1| of the file.
void plot_scan2d(const std::string& data, const std::string& png, const std::string& title,
                 const ParamRange& outer, const ParamRange& inner);

/// Running Lyapunov estimates after each block: rows (iterations, λ_1..λ_k).
void plot_lyapunov_convergence(const std::string& data, const std::string& png, const std::string& title, int k);

/// Section points as a point cloud: columns `col_x`, `col_y` (1-based) of `data`, one colour
/// per block (`blocks` orbits separated by two blank lines).
void plot_section_cloud(const std::string& data, const std::string& png, const std::string& title,
                        const std::string& xlabel, const std::string& ylabel, int col_x, int col_y, std::size_t blocks);

}  // namespace tapdyn::app
