// SPDX-License-Identifier: MIT
#pragma once
/// Data files and pictures of a DEM run (format: docs/formats.md; columns: docs/dem.md).
#include <string>
#include <vector>

#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::dem {

/// Adds the case (every key after overrides), the chosen Δt and the method references.
void describe(const DemCase& c, const RunResult& r, Provenance& p);

/// Writes the files the case asks for into `dir` (which must exist), each atomically:
/// trajectories.dat, com.dat, energy.dat, taps.dat. Returns their paths.
std::vector<std::string> write_outputs(const DemCase& c, const RunResult& r, const Provenance& base,
                                       const std::string& dir);

/// The per-tap section file (taps.dat): column names with units, rows, the legend notes, and
/// the whole table written atomically to `path` with provenance `p` (notes added).
std::vector<std::string> section_columns();
std::string section_rows(const std::vector<TapSection>& taps);
void section_notes(Provenance& p);
void write_sections(const std::string& path, const std::vector<TapSection>& taps, Provenance p);

/// Human-readable summary of a run (stdout of `tapdyn dem`).
std::string summary(const DemCase& c, const RunResult& r);

/// trajectories.png (y_k(t), like the paper's Figs. 3–5, with the floor and tap arrows) and
/// ke.png (KE/KE_max, like Fig. 6) from the files in `dir`. Returns the paths written.
std::vector<std::string> plot_outputs(const DemCase& c, const RunResult& r, const std::string& dir);

}  // namespace tapdyn::dem
