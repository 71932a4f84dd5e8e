// SPDX-License-Identifier: MIT
#include "tapdyn/app/flow_sweep.hpp"

#include <utility>

#include "ordered_parallel.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

namespace {
std::vector<Assignment> with_param(const FlowSweepConfig& c, double v) {
  std::vector<Assignment> s = c.sets;
  s.push_back({c.param.name, v});
  return s;
}
std::vector<std::vector<double>> effective(const FlowSweepConfig& c) {
  if (!c.ics.empty()) return c.ics;
  return {flows::find_flow(c.system).default_ic};
}
}  // namespace

void validate(const FlowSweepConfig& c) {
  const auto& e = flows::find_flow(c.system);
  bool known = false;
  for (const auto& p : e.parameters) known = known || p.name == c.param.name;
  if (!known) {
    std::string names;
    for (const auto& p : e.parameters) names += (names.empty() ? "" : ", ") + p.name;
    throw InvalidArgument("--param: unknown parameter '" + c.param.name + "' of flow " + e.name +
                          "; known: " + (names.empty() ? "none" : names));
  }
  for (const auto& a : c.sets)
    if (a.name == c.param.name)
      throw InvalidArgument("parameter '" + a.name + "' is swept by --param; do not --set it too");
  // The grid lies between its endpoints and every interval is convex: checking both suffices.
  const auto f0 = flows::make_flow(c.system, with_param(c, c.param.from));
  (void)flows::make_flow(c.system, with_param(c, c.param.to));
  for (const auto& ic : effective(c)) e.check_ic(ic, "--ic");
  flows::validate(c.section, f0);
  if (c.threads < 0) throw InvalidArgument("--threads = " + std::to_string(c.threads) + "; must be >= 0");
}

std::vector<std::string> flow_sweep_columns(const FlowSweepConfig& c) {
  std::vector<std::string> cols{c.param.name, "ic", "crossing", "t", "direction"};
  for (const auto& v : flows::find_flow(c.system).variables) cols.push_back(v);
  return cols;
}

FlowSweepSummary run_flow_sweep(const FlowSweepConfig& c, Provenance p, AtomicFile& out) {
  validate(c);
  return run_validated_flow_sweep(c, std::move(p), out);
}

FlowSweepSummary run_validated_flow_sweep(const FlowSweepConfig& c, Provenance p, AtomicFile& out) {
  const auto& e = flows::find_flow(c.system);
  const auto ics = effective(c);
  const long long begin = c.shard.begin(c.param.count), end = c.shard.end(c.param.count);
  // Per grid value: its rows, and per IC 0 ok, 1 short of crossings (time limit), 2 failed,
  // with the message. Computed by the ordered parallel engine (any thread order, collected in
  // grid order); the header counts the outcomes, so the rows are kept until all are done.
  struct FlowRows {
    std::string rows;
    std::vector<int> outcome;
    std::vector<std::string> messages;
    void clear() {
      rows.clear();
      outcome.clear();
      messages.clear();
    }
  };
  std::string body;
  std::vector<std::vector<int>> outcome;
  std::vector<std::vector<std::string>> messages;
  Progress progress("sweep " + c.param.name, end - begin);
  detail::ordered_parallel<FlowRows>(
      begin, end, detail::nthreads(c.threads),
      [&](long long gk, FlowRows& sl) {
        const double v = c.param.value(gk);
        const auto flow = flows::make_flow(c.system, with_param(c, v));
        for (std::size_t j = 0; j < ics.size(); ++j) {
          const Eigen::VectorXd ic = Eigen::Map<const Eigen::VectorXd>(ics[j].data(), static_cast<Eigen::Index>(ics[j].size()));
          const auto run = flows::run_section(flow, ic, c.section);
          sl.outcome.push_back(run.status == Status::ok ? 0 : (run.status == Status::not_converged ? 1 : 2));
          sl.messages.push_back(run.message);
          long long k = c.section.transient;
          for (const auto& x : run.points) {
            append_double(sl.rows, v);
            sl.rows += ' ' + std::to_string(j) + ' ' + std::to_string(++k) + ' ';
            flows::append_crossing(sl.rows, x);
          }
        }
        progress.advance();
      },
      [&](const FlowRows& sl) {
        body += sl.rows;
        outcome.push_back(sl.outcome);
        messages.push_back(sl.messages);
      });
  FlowSweepSummary sum;
  for (std::size_t g = 0; g < outcome.size(); ++g)
    for (std::size_t j = 0; j < outcome[g].size(); ++j) {
      ++sum.orbits;
      const int o = outcome[g][j];
      if (o == 0) ++sum.ok;
      else if (o == 1) ++sum.short_of_crossings;
      else ++sum.failed;
      if (o != 0 && sum.first_failure.empty())
        sum.first_failure = c.param.name + " = " + format_double(c.param.value(begin + static_cast<long long>(g))) +
                            ", ic " + std::to_string(j) + ": " + messages[g][j];
    }
  add_system_line(e, p);
  for (const auto& a : c.sets) add_assignment_line(a, p, "");
  p.add("param", c.param.name + "=" + c.param.to_string());
  for (std::size_t j = 0; j < ics.size(); ++j) {
    std::string s;
    for (double v : ics[j]) s += (s.empty() ? "" : ",") + format_double(v);
    p.add("ic " + std::to_string(j), s);
  }
  flows::describe(c.section, e, p);
  if (!c.shard.whole()) p.add("shard", std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count));
  p.add("orbits", std::to_string(sum.orbits) + ": " + std::to_string(sum.ok) + " ok, " +
                      std::to_string(sum.short_of_crossings) + " short of crossings (time limit), " +
                      std::to_string(sum.failed) + " failed");
  if (!sum.first_failure.empty()) p.add("first_failure", sum.first_failure);
  p.note("rows: every crossing recorded (after the transient) of every orbit, including orbits short of crossings;");
  p.note("crossing counts crossings from the start of the orbit, transient included; each orbit starts at t = 0");
  out.write(table_header(p, flow_sweep_columns(c)));
  if (!c.shard.whole()) out.start_digest();  // merge verifies the rows against the last line
  out.write(body);
  out.finish_digest();
  return sum;
}

}  // namespace tapdyn::app
