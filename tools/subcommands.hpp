// SPDX-License-Identifier: MIT
#pragma once
// The explicit list of subcommands; each is defined in tools/<name>.cpp.
#include "tapdyn/core/cli.hpp"

namespace tapdyn::tools {
cli::Subcommand add_systems(CLI::App& app);
cli::Subcommand add_orbit(CLI::App& app);
cli::Subcommand add_sweep(CLI::App& app);
cli::Subcommand add_lyapunov(CLI::App& app);
cli::Subcommand add_scan2d(CLI::App& app);
cli::Subcommand add_merge(CLI::App& app);
cli::Subcommand add_periodic(CLI::App& app);
cli::Subcommand add_continue(CLI::App& app);
cli::Subcommand add_dem(CLI::App& app);
cli::Subcommand add_bsr(CLI::App& app);
cli::Subcommand add_compare(CLI::App& app);
cli::Subcommand add_hamiltonian(CLI::App& app);
cli::Subcommand add_invariants(CLI::App& app);
cli::Subcommand add_poincare(CLI::App& app);
cli::Subcommand add_dimension(CLI::App& app);
}  // namespace tapdyn::tools
