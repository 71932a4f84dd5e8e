// SPDX-License-Identifier: MIT
#pragma once
/// `--plot` pictures: gnuplot with the pngcairo terminal, written atomically.
#include <string>
#include <string_view>

namespace tapdyn {

/// True when a `gnuplot` executable with the pngcairo terminal is on PATH.
bool gnuplot_available();

/// Throws IoError with install advice unless gnuplot_available(); call before long runs.
void require_gnuplot();

/// Quotes a string for a gnuplot script (single quotes, '' for a quote).
std::string gnuplot_quote(std::string_view s);

/// Renders `script` (plot commands, without terminal/output settings) into the PNG file
/// `png_path` of `width`×`height` pixels. The picture is written to a temporary file and
/// renamed on success. Throws IoError with gnuplot's message on failure.
void render_png(const std::string& png_path, const std::string& script, int width = 1000,
                int height = 700);

}  // namespace tapdyn
