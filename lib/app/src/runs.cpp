// SPDX-License-Identifier: MIT
#include "tapdyn/app/runs.hpp"

#include <cstdio>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "common.hpp"

namespace tapdyn::app {


void validate(const RunSpec& s) {
  const auto m = maps::make_map(s.system, s.sets);
  const auto& entry = maps::info(m);
  for (const auto& ic : s.ics) entry.check_ic(ic, "--ic");
}

std::vector<std::vector<double>> effective_ics(const RunSpec& s) {
  if (!s.ics.empty()) return s.ics;
  return {maps::find_map(s.system).default_ic};
}

void describe(const RunSpec& s, Provenance& p) {
  const auto m = maps::make_map(s.system, s.sets);
  const auto& entry = maps::info(m);
  add_system_line(entry, p);
  for (const auto& a : s.sets) add_assignment_line(a, p);
  for (const auto& a : maps::parameters(m)) p.add("parameter " + a.name, a.value);
  const auto ics = effective_ics(s);
  for (std::size_t i = 0; i < ics.size(); ++i) {
    std::string t;
    for (std::size_t j = 0; j < ics[i].size(); ++j) t += (j ? "," : "") + format_double(ics[i][j]);
    p.add("ic " + std::to_string(i), t + (s.ics.empty() ? " (default)" : ""));
  }
}

std::vector<analysis::LyapunovResult> lyapunov_runs(const RunSpec& s, const analysis::LyapunovOptions& o) {
  validate(s);
  const auto m = maps::make_map(s.system, s.sets);
  analysis::validate(o, maps::dimension(m));
  std::vector<analysis::LyapunovResult> out;
  for (const auto& ic : effective_ics(s)) {
    out.push_back(std::visit(
        [&](const auto& map) {
          using State = typename std::decay_t<decltype(map)>::State;
          return analysis::lyapunov_spectrum(map, detail::to_state<State>(ic), o);
        },
        m));
  }
  return out;
}

double orbit_memory(long long n_ics, long long record, int dim) {
  const double n = static_cast<double>(record), d = static_cast<double>(dim), ics = static_cast<double>(n_ics);
  const double analysis = vector_bytes(n, 8.0 * d);                                          // one ic at a time
  const double copies = ics * (vector_bytes(n, static_cast<double>(sizeof(Eigen::VectorXd))) + heap_blocks_bytes(n, 8.0 * d));
  const double text = 2.0 * ics * n * row_text_bytes(d + 2.0);
  return analysis + copies + text;
}

std::vector<OrbitRun> orbit_runs(const RunSpec& s, const analysis::OrbitOptions& o) {
  validate(s);
  analysis::validate(o);
  const auto m = maps::make_map(s.system, s.sets);
  std::vector<OrbitRun> out;
  for (const auto& ic : effective_ics(s)) {
    out.push_back(std::visit(
        [&](const auto& map) {
          using State = typename std::decay_t<decltype(map)>::State;
          auto r = analysis::orbit(map, detail::to_state<State>(ic), o);
          OrbitRun run{r.status, r.message, {}, r.period};
          run.points.reserve(r.points.size());
          for (const auto& p : r.points) run.points.emplace_back(p);
          return run;
        },
        m));
  }
  return out;
}

}  // namespace tapdyn::app

namespace tapdyn::app {

namespace {
int n_exponents(const analysis::LyapunovOptions& o, const RunSpec& s) {
  return o.exponents == 0 ? static_cast<int>(maps::find_map(s.system).variables.size()) : o.exponents;
}
}  // namespace

std::string lyapunov_report(const RunSpec& s, const analysis::LyapunovOptions& o,
                            const std::vector<analysis::LyapunovResult>& results) {
  const auto ics = effective_ics(s);
  std::string t;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    std::string ic;
    for (std::size_t j = 0; j < ics[i].size(); ++j) ic += (j ? ", " : "") + format_double(ics[i][j]);
    t += s.system + " from (" + ic + "): " + std::to_string(o.iterations) + " iterations after " +
         std::to_string(o.transient) + " transient, " + std::to_string(o.blocks) + " blocks\n";
    if (!append_exponent_report(t, r, "lambda_i", 22)) continue;
    if (r.exponents.size() == static_cast<Eigen::Index>(ics[i].size())) {
      t += "  sum = " + format_double(r.exponents.sum()) + "   <ln|det J|> = " + format_double(r.mean_log_det) +
           "   Kaplan-Yorke dimension = " + format_double(analysis::kaplan_yorke_dimension(r.exponents)) + "\n";
    }
  }
  return t;
}

void write_lyapunov_table(const RunSpec& s, const analysis::LyapunovOptions& o,
                          const std::vector<analysis::LyapunovResult>& results, Provenance p, AtomicFile& out) {
  describe(s, p);
  detail::describe_options("", o, p);
  p.note("method: QR (Householder) re-orthonormalisation every iteration; Benettin et al., Meccanica 15, 9 (1980)");
  p.note("rows: one per initial condition whose orbit stayed finite; ic indexes the ic lines above; stderr over blocks");
  out.write(exponent_table(p, n_exponents(o, s), results));
}

void write_lyapunov_convergence(const analysis::LyapunovResult& r, const analysis::LyapunovOptions& o,
                                AtomicFile& out) {
  std::string s = "# running estimates of the exponents after each block\n# iterations";
  for (int j = 0; j < r.exponents.size(); ++j) s += " lambda_" + std::to_string(j + 1);
  s += "\n";
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(r.exponents.size());
  const long long len = o.iterations / o.blocks;
  for (std::size_t b = 0; b < r.block_means.size(); ++b) {
    acc += r.block_means[b];
    s += std::to_string(static_cast<long long>(b + 1) * len);
    for (int j = 0; j < acc.size(); ++j) s += " " + format_double(acc(j) / static_cast<double>(b + 1));
    s += "\n";
  }
  out.write(s);
}

void write_orbit_table(const RunSpec& s, const analysis::OrbitOptions& o, const std::vector<OrbitRun>& runs,
                       Provenance p, AtomicFile& out) {
  describe(s, p);
  detail::describe_options("", o, p);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    p.add("status " + std::to_string(i),
          std::string(to_string(runs[i].status)) + (runs[i].message.empty() ? "" : ": " + runs[i].message));
    p.add("period " + std::to_string(i), static_cast<long long>(runs[i].period));
  }
  p.note("rows: the recorded points of each orbit with status ok; n counts map iterations");
  std::vector<std::string> cols{"ic", "n"};
  const auto& vars = maps::find_map(s.system).variables;
  cols.insert(cols.end(), vars.begin(), vars.end());
  std::string rows = table_header(p, cols);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    long long n = o.transient;
    for (const auto& x : runs[i].points) {
      rows += std::to_string(i) + " " + std::to_string(++n);
      for (int j = 0; j < x.size(); ++j) {
        rows += ' ';
        append_double(rows, x(j));
      }
      rows += '\n';
    }
  }
  out.write(rows);
}

}  // namespace tapdyn::app
