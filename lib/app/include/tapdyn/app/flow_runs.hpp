// SPDX-License-Identifier: MIT
#pragma once
/// Lyapunov spectra of catalogue flows for `tapdyn lyapunov`: the readable report and the data file.
#include <string>
#include <vector>

#include "tapdyn/core/table.hpp"
#include "tapdyn/flows/catalogue.hpp"
#include "tapdyn/app/runs.hpp"

namespace tapdyn::app {

/// Table of each run: exponents per unit time with standard errors, and for the full
/// spectrum their sum, the divergence (when constant) and the Kaplan–Yorke dimension.
std::string flow_lyapunov_report(const flows::AnyFlow& flow, const std::vector<std::vector<double>>& ics,
                                 const flows::FlowLyapunovOptions& o,
                                 const std::vector<flows::FlowLyapunovResult>& results);

/// Data file: provenance (system, parameters, each IC with its status, options) and
/// exponent_table rows.
void write_flow_lyapunov_table(const flows::AnyFlow& flow, const std::vector<std::vector<double>>& ics,
                               const flows::FlowLyapunovOptions& o,
                               const std::vector<flows::FlowLyapunovResult>& results, Provenance p,
                               AtomicFile& out);

}  // namespace tapdyn::app
