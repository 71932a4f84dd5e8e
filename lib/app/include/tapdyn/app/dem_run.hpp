// SPDX-License-Identifier: MIT
#pragma once
/// `tapdyn dem`: a DEM case run and written as a set of data files, with its pictures
/// (format: docs/formats.md; columns: docs/methods/dem.md).
#include <string>
#include <vector>

#include "tapdyn/app/report.hpp"
#include "tapdyn/core/output_set.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::app {

/// A DEM case as the command line names it: a case file (empty: the built-in Fig. 6 case) and
/// `--set key=value` overrides.
struct CaseSource {
  std::string case_file;
  std::vector<std::string> sets;
};
/// Reads the case and applies the overrides (InvalidArgument naming the key, IoError).
dem::DemCase load_case(const CaseSource& s);

/// Adds the case (every key after overrides), the chosen Δt and the method references.
void describe_dem(const dem::DemCase& c, const dem::RunResult& r, Provenance& p);

/// Every file `tapdyn dem` can write into its directory, data and pictures (the OutputSet family).
const std::vector<std::string>& dem_files();
/// Opens the files the case asks for in `set`: trajectories.dat, com.dat, energy.dat, taps.dat.
void write_dem_outputs(const dem::DemCase& c, const dem::RunResult& r, const Provenance& base, OutputSet& set);

/// The per-tap section file (taps.dat): column names with units, rows, the legend notes (also
/// the columns of `tapdyn sweep --system dem-column`).
std::vector<std::string> dem_section_columns();
std::string dem_section_rows(const std::vector<dem::TapSection>& taps);
void dem_section_notes(Provenance& p);

/// Human-readable summary of a run (stdout of `tapdyn dem`).
std::string dem_summary(const dem::DemCase& c, const dem::RunResult& r);

/// trajectories.png (y_k(t), like the paper's Figs. 3–5, with the floor and tap arrows) and
/// ke.png (KE/KE_max, like Fig. 6) from the files in `dir`. Returns the paths written.
std::vector<std::string> plot_dem_outputs(const dem::DemCase& c, const dem::RunResult& r, const std::string& dir);

struct DemOptions {
  CaseSource source;
  std::string dir;            ///< output directory, created after a successful run
  bool plot = false;          ///< also draw the pictures (gnuplot checked before the run)
  bool progress = true;       ///< the progress line on stderr
  std::string command_line;   ///< for the provenance
};
/// `tapdyn dem`: checks the case and the directory, runs, and (only if the run worked) writes
/// the files as one set: those of an earlier `dem` run in the directory that this one does not
/// write are removed. Bad input throws before the run.
RunReport run_dem(const DemOptions& o);

}  // namespace tapdyn::app
