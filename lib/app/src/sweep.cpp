// SPDX-License-Identifier: MIT
#include "tapdyn/app/sweep.hpp"

#include <cmath>
#include <utility>

#include "map_runs.hpp"
#include "ordered_parallel.hpp"
#include "tapdyn/app/runs.hpp"
#include "tapdyn/core/memory.hpp"

namespace tapdyn::app {

namespace {

using namespace detail;
using maps::AnyMap;

/// Initial conditions of grid point `grid_index`, as map states.
template <class State>
std::vector<State> point_ics(const SweepConfig& c, const SystemInfo& entry, long long grid_index) {
  std::vector<State> out;
  if (c.ics.empty() && c.random_ics == 0) out.push_back(to_state<State>(entry.default_ic));
  for (const auto& ic : c.ics) out.push_back(to_state<State>(ic));
  for (int j = 0; j < c.random_ics; ++j) {
    const std::uint64_t h = splitmix64(c.seed ^ splitmix64(static_cast<std::uint64_t>(grid_index) * 0x100000001B3ULL +
                                                             static_cast<std::uint64_t>(j)));
    out.push_back(random_in_box<State>(entry, h));
  }
  return out;
}

/// One orbit of one grid value: rows of the points file and of the orbit table.
template <class M>
void one_orbit(const SweepConfig& c, const M& map, double pval, int ic_index, const state_t<M>& x0,
               state_t<M>& final_state, std::string& rows, std::string& orbit_rows, Tally& tally) {
  const Evaluation<M> e = evaluate(map, x0, c.orbit, c.lyapunov ? &c.lyap : nullptr);
  const auto& orb = e.orb;
  const auto& ly = e.ly;
  const Status status = e.status;
  const std::string& message = e.message;
  const long long iterations = e.iterations;
  final_state = orb.final_state;
  tally.add(status, message.empty() ? std::string() : "at " + c.param.name + " = " + format_double(pval) + ", ic " +
                                                          std::to_string(ic_index) + ": " + message);
  append_double(orbit_rows, pval);
  orbit_rows += ' ';
  append_int(orbit_rows, ic_index);
  append_values(orbit_rows, x0);
  orbit_rows += ' ';
  append_int(orbit_rows, code(status));
  orbit_rows += ' ';
  append_int(orbit_rows, status == Status::ok ? orb.period : 0);
  orbit_rows += ' ';
  append_int(orbit_rows, iterations);
  orbit_rows += '\n';
  if (status != Status::ok) return;
  std::string tail;
  tail += ' ';
  append_int(tail, orb.period);
  if (c.lyapunov) {
    append_values(tail, ly.exponents);
    append_values(tail, ly.standard_errors);
  }
  tail += '\n';
  long long n = c.orbit.transient;
  for (const auto& x : orb.points) {
    ++n;
    append_double(rows, pval);
    rows += ' ';
    append_int(rows, ic_index);
    rows += ' ';
    append_int(rows, n);
    append_values(rows, x);
    rows += tail;
  }
}

template <class M>
Tally sweep_typed(const SweepConfig& c, const SystemInfo& entry, AtomicFile& points, AtomicFile* orbits,
                  bool show_progress, const std::string& identity) {
  using State = state_t<M>;
  const long long size = c.param.count;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  const long long n_local = end - begin;
  auto grid_index = [&](long long k) { return c.descending ? size - 1 - k : k; };
  // Under the distributed engine, its rank-0 progress (over all ranks) is the one shown
  // (a total of 0 leaves the display to it).
  Progress progress("sweep " + c.param.name, use_distributed(c.dist) ? 0 : n_local, show_progress);
  Tally tally;
  const int nt = nthreads(c.threads);
  if (c.warm_start) {
    // Each value starts where the previous one ended: sequential along the grid, parallel
    // over the initial conditions of one value.
    std::vector<State> state = point_ics<State>(c, entry, grid_index(begin));
    const int n_ic = static_cast<int>(state.size());
    std::vector<Slot> slots(static_cast<std::size_t>(n_ic));
    for (long long k = begin; k < end; ++k) {
      const double v = c.param.value(grid_index(k));
      const M map = std::get<M>(maps::make_map(c.system, sets_with(c.sets, c.param.name, v)));
      std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n_ic));
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
      for (int j = 0; j < n_ic; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        Slot& sl = slots[uj];
        sl.rows.clear();
        sl.orows.clear();
        sl.tally = Tally{};
        try {  // no exception may leave the parallel region
          State fin = state[uj];
          one_orbit(c, map, v, j, state[uj], fin, sl.rows, sl.orows, sl.tally);
          state[uj] = fin;
        } catch (...) {
          errors[uj] = std::current_exception();
        }
      }
      for (const auto& err : errors)  // the lowest initial condition's, whatever the thread count
        if (err) std::rethrow_exception(err);
      for (const Slot& sl : slots) {  // in IC order, so the first failure is the first in grid order
        points.write(sl.rows);
        if (orbits) orbits->write(sl.orows);
        tally.merge(sl.tally);
      }
      progress.advance();
    }
    return tally;
  }
  // Independent grid values: computed in parallel, written in grid order.
  DistributedRun run;
  run.identity = identity;
  run.what = "sweep";
  run.where = [&](long long k) {
    return "at " + c.param.name + " = " + format_double(c.param.value(grid_index(k))) + " (grid index " +
           std::to_string(grid_index(k)) + ")";
  };
  run_rows(
      begin, end, nt, c.dist, run,
      [&](long long k, Slot& sl) {
        const long long gi = grid_index(k);
        const double v = c.param.value(gi);
        const M map = std::get<M>(maps::make_map(c.system, sets_with(c.sets, c.param.name, v)));
        const std::vector<State> ics = point_ics<State>(c, entry, gi);
        for (int j = 0; j < static_cast<int>(ics.size()); ++j) {
          State fin;
          one_orbit(c, map, v, j, ics[static_cast<std::size_t>(j)], fin, sl.rows, sl.orows, sl.tally);
        }
        progress.advance();
      },
      points, orbits, tally);
  return tally;
}

std::vector<std::string> orbit_columns(const std::string& param, const SystemInfo& entry) {
  std::vector<std::string> cols{param, "ic"};
  for (const auto& v : entry.variables) cols.push_back("ic_" + v);
  cols.insert(cols.end(), {"status", "period", "iterations"});
  return cols;
}

}  // namespace

void validate(const SweepConfig& c) {
  validate_common(c.system, c.sets, {&c.param});
  const SystemInfo& entry = maps::find_map(c.system);
  for (const auto& ic : c.ics) entry.check_ic(ic);
  if (c.random_ics < 0) throw InvalidArgument("random_ics = " + std::to_string(c.random_ics) + "; must be >= 0");
  analysis::validate(c.orbit);
  if (c.lyapunov) analysis::validate(c.lyap, static_cast<int>(entry.variables.size()));
  if (c.threads < 0) throw InvalidArgument("threads = " + std::to_string(c.threads) + "; must be >= 0 (0: all cores)");
  if (c.warm_start && !c.shard.whole()) {
    throw InvalidArgument("--warm-start makes each grid value start from the previous one, so the grid cannot be "
                          "split with --shard; run it whole");
  }
  if (c.warm_start && (distributed::size() > 1 || c.dist.resume)) {
    throw InvalidArgument("--warm-start is sequential along the grid: run it as one process, without mpirun and --resume");
  }
  if (c.shard.count > c.param.count) {
    throw InvalidArgument("--shard " + std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count) +
                          ": more shards than grid values (" + std::to_string(c.param.count) + ")");
  }
  // In flight: each thread's orbit of --record points, and the rows of every grid value of
  // ordered_parallel's window (or of every initial condition of one value, --warm-start) as text.
  const double dim = static_cast<double>(entry.variables.size()), record = static_cast<double>(c.orbit.record);
  const double ics = static_cast<double>(std::max<std::size_t>(c.ics.size(), 1)) + c.random_ics;
  const int nt = nthreads(c.threads);
  const double window = std::max(128.0, 32.0 * nt);
  require_memory(nt * vector_bytes(record, 8.0 * dim) + window * ics * record * row_text_bytes(dim + 4.0),
                 "--record = " + std::to_string(c.orbit.record));
}

std::vector<std::string> sweep_columns(const SweepConfig& c) {
  const SystemInfo& entry = maps::find_map(c.system);
  std::vector<std::string> cols{c.param.name, "ic", "n"};
  for (const auto& v : entry.variables) cols.push_back(v);
  cols.push_back("period");
  if (c.lyapunov) {
    const int k = c.lyap.exponents == 0 ? static_cast<int>(entry.variables.size()) : c.lyap.exponents;
    for (int i = 1; i <= k; ++i) cols.push_back("lambda_" + std::to_string(i));
    for (int i = 1; i <= k; ++i) cols.push_back("stderr_" + std::to_string(i));
  }
  return cols;
}

SweepSummary run_sweep(const SweepConfig& c, Provenance base, AtomicFile& points, AtomicFile* orbits,
                       bool show_progress) {
  validate(c);
  return run_validated_sweep(c, std::move(base), points, orbits, show_progress);
}

SweepSummary run_validated_sweep(const SweepConfig& c, Provenance base, AtomicFile& points, AtomicFile* orbits,
                                 bool show_progress) {
  const SystemInfo& entry = maps::find_map(c.system);
  describe_system(c.system, c.sets, {&c.param}, base);
  base.add("param " + c.param.name, c.param.to_string() + " (" + std::string(to_string(c.param.scale)) +
                                        (c.descending ? ", descending" : ", ascending") + ")");
  for (std::size_t i = 0; i < c.ics.size(); ++i) base.add("ic " + std::to_string(i), join_numbers(c.ics[i]));
  if (c.ics.empty() && c.random_ics == 0) base.add("ic 0", join_numbers(entry.default_ic) + " (default)");
  if (c.random_ics > 0) {
    base.add("random_ics", static_cast<long long>(c.random_ics));
    base.add("seed", static_cast<long long>(c.seed));
  }
  describe_options("", c.orbit, base);
  if (c.lyapunov) describe_options("lyapunov_", c.lyap, base);
  base.add("warm_start", std::string(c.warm_start ? "yes" : "no"));
  if (!c.shard.whole()) base.add("shard", shard_text(c.shard, c.param.count));
  status_legend(base);
  base.note("rows: one per recorded point of every orbit with status ok; n counts map iterations");
  const std::string header = table_header(base, sweep_columns(c));
  points.write(header);
  if (orbits) orbits->write(table_header(base, orbit_columns(c.param.name, entry)));
  const Tally t = run_typed_on_files(c.system, c.sets, c.shard, points, orbits, [&](auto type) {
    return sweep_typed<typename decltype(type)::type>(c, entry, points, orbits, show_progress, header);
  });
  return to_summary(t);
}

}  // namespace tapdyn::app
