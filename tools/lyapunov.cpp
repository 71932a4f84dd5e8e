// SPDX-License-Identifier: MIT
// tapdyn lyapunov: Lyapunov spectrum of a map (QR method) or of a flow (variational
// equations, Benettin QR at a fixed interval) with standard errors. Binds the flags; the
// backend is app::run_lyapunov_command.
#include <memory>

#include "flow_flags.hpp"
#include "subcommands.hpp"
#include "tapdyn/app/lyapunov_command.hpp"

namespace tapdyn::tools {

cli::Subcommand add_lyapunov(CLI::App& app) {
  auto f = std::make_shared<app::LyapunovCommand>();
  auto* sub = app.add_subcommand("lyapunov", "Lyapunov spectrum of a map or a flow by QR re-orthonormalisation");
  sub->footer("Example: tapdyn lyapunov --system henon --iterations 1e6\n"
              "         tapdyn lyapunov --system lorenz --time 2e4 --interval 0.5 --transient 50\n"
              "Flows: variational equations integrated with the flow, QR every --interval; exponents per unit time;\n"
              "--transient is then a time (integer time units, default 100), --iterations does not apply.\n"
              "Prints a table; -o FILE also writes one row per initial condition: ic, lambda_1..k, stderr_1..k.\n"
              "--plot draws the convergence of the first initial condition's run.\n"
              "Exponents are per iteration (natural log). Exit 1 if an orbit escapes or becomes non-finite.");
  cli::add_system_flags(*sub, f->sys);
  cli::bind_fields(*sub, f->opt);
  sub->add_option("--time", f->time, "flows: averaging time (time units)")->default_str("1e4");
  sub->add_option("--interval", f->interval, "flows: time between QR re-orthonormalisations (time units)")->default_str("1");
  add_integrator_flags(*sub, f->integrator);
  cli::add_output_flags(*sub, f->sys, "data file (default '-': only the table, on stdout)");
  return with_backend(sub, f, &app::run_lyapunov_command);
}

const Registration register_lyapunov{"lyapunov", 40, add_lyapunov};

}  // namespace tapdyn::tools
