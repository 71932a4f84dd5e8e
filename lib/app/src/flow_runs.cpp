// SPDX-License-Identifier: MIT
#include "tapdyn/app/flow_runs.hpp"

#include <cstdio>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

std::string flow_lyapunov_report(const flows::AnyFlow& flow, const std::vector<std::vector<double>>& ics,
                                 const flows::FlowLyapunovOptions& o,
                                 const std::vector<flows::FlowLyapunovResult>& results) {
  const auto& e = flows::info(flow);
  const int d = flows::dimension(flow);
  const int k = o.exponents == 0 ? d : o.exponents;
  std::string t;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    std::string ic;
    for (std::size_t j = 0; j < ics[i].size(); ++j) ic += (j ? ", " : "") + format_double(ics[i][j]);
    t += e.name + " from (" + ic + "): time " + format_double(o.time) + " after " + format_double(o.transient) +
         " transient, QR every " + format_double(o.interval) + ", " + std::to_string(o.blocks) + " blocks, " +
         std::string(flows::to_string(o.integrator.method)) + " rtol " + format_double(o.integrator.rtol) + " atol " +
         format_double(o.integrator.atol) + "\n";
    if (!append_exponent_report(t, r, "lambda_i (per unit time)", 26)) continue;
    if (k == d) {
      t += "  sum = " + format_double(r.exponents.sum());
      if (!e.divergence.empty())
        t += "   div f = " + e.divergence + " = " +
             format_double(flows::divergence(flow, Eigen::VectorXd::Zero(d), 0.0));
      t += "   Kaplan-Yorke dimension = " + format_double(analysis::kaplan_yorke_dimension(r.exponents)) + "\n";
    }
  }
  return t;
}

void write_flow_lyapunov_table(const flows::AnyFlow& flow, const std::vector<std::vector<double>>& ics,
                               const flows::FlowLyapunovOptions& o,
                               const std::vector<flows::FlowLyapunovResult>& results, Provenance p,
                               AtomicFile& out) {
  const auto& e = flows::info(flow);
  const int k = o.exponents == 0 ? flows::dimension(flow) : o.exponents;
  add_system_line(e, p);
  for (const auto& a : flows::parameters(flow)) p.add(a.name, a.value);
  for (std::size_t i = 0; i < ics.size(); ++i) {
    std::string ic;
    for (double v : ics[i]) ic += (ic.empty() ? "" : ",") + format_double(v);
    p.add("ic " + std::to_string(i), ic);
    p.add("status " + std::to_string(i), std::string(to_string(results[i].status)) +
                                            (results[i].message.empty() ? "" : ": " + results[i].message));
  }
  p.add("time", o.time);
  p.add("transient", o.transient);
  p.add("interval", o.interval);
  p.add("blocks", static_cast<long long>(o.blocks));
  p.add("exponents", static_cast<long long>(k));
  p.add("stepper", std::string(flows::to_string(o.integrator.method)));
  p.add("rtol", o.integrator.rtol);
  p.add("atol", o.integrator.atol);
  p.add("initial_dt", o.integrator.initial_dt);
  p.add("max_dt", o.integrator.max_dt);
  p.note("method: variational equations with the flow, QR (Householder) every interval; Benettin et al., Meccanica 15, 9 (1980)");
  p.note("rows: one per initial condition whose run is ok; exponents per unit time; stderr over blocks");
  out.write(exponent_table(p, k, results));
}

}  // namespace tapdyn::app
