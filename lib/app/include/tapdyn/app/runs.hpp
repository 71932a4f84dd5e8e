// SPDX-License-Identifier: MIT
#pragma once
/// Single runs on catalogue maps (by name): orbits and Lyapunov spectra from a list of
/// initial conditions, with the provenance of each.
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::app {

/// A catalogue map, its overrides and initial conditions (default IC if `ics` is empty).
struct RunSpec {
  std::string system;
  std::vector<Assignment> sets;
  std::vector<std::vector<double>> ics;
};
/// Checks system, parameters and IC dimensions; throws InvalidArgument.
void validate(const RunSpec& s);
/// The ICs actually used (the default one if none were given).
std::vector<std::vector<double>> effective_ics(const RunSpec& s);
/// Adds system, parameters and ICs to a provenance block.
void describe(const RunSpec& s, Provenance& p);

/// Bytes a table row of `numbers` values takes as text at most (25 characters a number: the
/// shortest round-trip form of a double is at most 24, plus the separator).
inline double row_text_bytes(double numbers) { return 25.0 * numbers; }
/// Bytes held at the peak of orbit_runs and write_orbit_table: `record` points of a `dim`-dimensional
/// map for each of `n_ics` initial conditions (the analysis's fixed-size states, their VectorXd
/// copies) and the table's text, which may be doubled by the string's growth. For require_memory.
double orbit_memory(long long n_ics, long long record, int dim);

/// Lyapunov spectrum from each initial condition.
std::vector<analysis::LyapunovResult> lyapunov_runs(const RunSpec& s, const analysis::LyapunovOptions& o);

/// An orbit from one IC with dynamic-size points (for writing).
struct OrbitRun {
  Status status = Status::not_run;
  std::string message;
  std::vector<Eigen::VectorXd> points;
  int period = 0;
};
std::vector<OrbitRun> orbit_runs(const RunSpec& s, const analysis::OrbitOptions& o);

}  // namespace tapdyn::app

namespace tapdyn::app {

/// Human-readable table of the spectra (stdout of `tapdyn lyapunov`): per IC the exponents
/// with standard errors, and for full spectra the sum, ⟨ln|det J|⟩ and the Kaplan–Yorke dimension.
std::string lyapunov_report(const RunSpec& s, const analysis::LyapunovOptions& o,
                            const std::vector<analysis::LyapunovResult>& results);

/// Appends the report of one spectrum R (status, message, exponents, standard_errors): its status
/// line if it failed (then returns false), else one line per exponent, i, λ_i under `title` and
/// the standard error (3 digits), right-aligned in `width` and 12 characters.
template <class R>
bool append_exponent_report(std::string& t, const R& r, const std::string& title, std::size_t width) {
  const auto pad = [](std::string s, std::size_t w) {
    if (s.size() < w) s.insert(0, w - s.size(), ' ');
    return s;
  };
  if (r.status != Status::ok) {
    t += "  status " + std::string(to_string(r.status)) + ": " + r.message + "\n";
    return false;
  }
  t += "  i  " + pad(title, width) + pad("stderr", 12) + "\n";
  for (int j = 0; j < r.exponents.size(); ++j) {
    char se[32];
    std::snprintf(se, sizeof se, "%.3g", r.standard_errors(j));
    t += "  " + std::to_string(j + 1) + "  " + pad(format_double(r.exponents(j)), width) + pad(se, 12) + "\n";
  }
  return true;
}

/// Column names ic, lambda_1..k, stderr_1..k and one row per result whose status is ok
/// (`ic` is the index into the initial conditions). R has status, exponents, standard_errors.
template <class R>
std::string exponent_table(const Provenance& p, int k, const std::vector<R>& results) {
  std::vector<std::string> cols{"ic"};
  for (int j = 1; j <= k; ++j) cols.push_back("lambda_" + std::to_string(j));
  for (int j = 1; j <= k; ++j) cols.push_back("stderr_" + std::to_string(j));
  std::string rows = table_header(p, cols);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (r.status != Status::ok) continue;
    rows += std::to_string(i);
    for (int j = 0; j < r.exponents.size(); ++j) rows += " " + format_double(r.exponents(j));
    for (int j = 0; j < r.standard_errors.size(); ++j) rows += " " + format_double(r.standard_errors(j));
    rows += "\n";
  }
  return rows;
}

/// Data file of the spectra: one row per IC whose run is ok, columns lambda_1..k stderr_1..k.
void write_lyapunov_table(const RunSpec& s, const analysis::LyapunovOptions& o,
                          const std::vector<analysis::LyapunovResult>& results, Provenance p, AtomicFile& out);

/// Running estimates after each block (rows: iterations, λ_1..λ_k) for convergence plots.
void write_lyapunov_convergence(const analysis::LyapunovResult& r, const analysis::LyapunovOptions& o,
                                AtomicFile& out);

/// Orbit file: columns ic, n, the state variables; statuses and periods in the header.
void write_orbit_table(const RunSpec& s, const analysis::OrbitOptions& o, const std::vector<OrbitRun>& runs,
                       Provenance p, AtomicFile& out);

}  // namespace tapdyn::app
