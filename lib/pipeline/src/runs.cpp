// SPDX-License-Identifier: MIT
#include "tapdyn/pipeline/runs.hpp"

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::pipeline {

namespace {
template <class State>
State to_state(const std::vector<double>& v) {
  State s;
  for (int i = 0; i < s.size(); ++i) s(i) = v[static_cast<std::size_t>(i)];
  return s;
}
}  // namespace

void validate(const RunSpec& s) {
  const auto m = maps::make_map(s.system, s.sets);
  const auto& entry = maps::info(m);
  for (const auto& ic : s.ics) {
    if (ic.size() != entry.variables.size()) {
      throw InvalidArgument("--ic has " + std::to_string(ic.size()) + " value(s); system " + entry.name + " needs " +
                            std::to_string(entry.variables.size()));
    }
  }
}

std::vector<std::vector<double>> effective_ics(const RunSpec& s) {
  if (!s.ics.empty()) return s.ics;
  return {maps::find_map(s.system).default_ic};
}

void describe(const RunSpec& s, Provenance& p) {
  const auto m = maps::make_map(s.system, s.sets);
  const auto& entry = maps::info(m);
  p.add("system", entry.name + " (" + entry.source + ")");
  for (const auto& a : s.sets) p.add("set " + a.name, a.value);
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
          return analysis::lyapunov_spectrum(map, to_state<State>(ic), o);
        },
        m));
  }
  return out;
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
          auto r = analysis::orbit(map, to_state<State>(ic), o);
          OrbitRun run{r.status, r.message, {}, r.period};
          run.points.reserve(r.points.size());
          for (const auto& p : r.points) run.points.emplace_back(p);
          return run;
        },
        m));
  }
  return out;
}

}  // namespace tapdyn::pipeline
