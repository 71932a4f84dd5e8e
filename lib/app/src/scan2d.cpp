// SPDX-License-Identifier: MIT
#include "tapdyn/app/sweep.hpp"

#include <cmath>

#include "map_runs.hpp"
#include "ordered_parallel.hpp"
#include "tapdyn/app/runs.hpp"
#include "tapdyn/core/memory.hpp"

namespace tapdyn::app {

using namespace detail;
using maps::AnyMap;

void validate(const ScanConfig& c) {
  validate_common(c.system, c.sets, {&c.param, &c.param2});
  const SystemInfo& entry = maps::find_map(c.system);
  if (!c.ic.empty()) entry.check_ic(c.ic);
  analysis::validate(c.orbit);
  analysis::validate(c.lyap, static_cast<int>(entry.variables.size()));
  if (c.threads < 0) throw InvalidArgument("threads = " + std::to_string(c.threads) + "; must be >= 0 (0: all cores)");
  const long long size = c.param.count * c.param2.count;
  if (c.shard.count > size) throw InvalidArgument("--shard: more shards than grid cells");
  // Each thread holds one orbit of --record points at a time; the rows in flight are a few
  // short lines per grid value (ordered_parallel's window).
  const double dim = static_cast<double>(entry.variables.size());
  const double window = std::max(128.0, 32.0 * nthreads(c.threads));
  require_memory(nthreads(c.threads) * vector_bytes(static_cast<double>(c.orbit.record), 8.0 * dim) +
                     window * 2.0 * row_text_bytes(dim + 6.0),
                 "--record = " + std::to_string(c.orbit.record));
}

std::vector<std::string> scan_columns(const ScanConfig& c) {
  const int d = static_cast<int>(maps::find_map(c.system).variables.size());
  const int k = c.lyap.exponents == 0 ? d : c.lyap.exponents;
  std::vector<std::string> cols{c.param.name, c.param2.name, "period"};
  for (int i = 1; i <= k; ++i) cols.push_back("lambda_" + std::to_string(i));
  for (int i = 1; i <= k; ++i) cols.push_back("stderr_" + std::to_string(i));
  return cols;
}

namespace {
template <class M>
Tally scan_typed(const ScanConfig& c, const SystemInfo& entry, AtomicFile& out, AtomicFile* status_out,
                 const std::string& identity) {
  using State = state_t<M>;
  const long long n2 = c.param2.count;
  const long long size = c.param.count * n2;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  State x0;
  const std::vector<double>& ic = c.ic.empty() ? entry.default_ic : c.ic;
  for (int i = 0; i < x0.size(); ++i) x0(i) = ic[static_cast<std::size_t>(i)];
  // Under the distributed engine, its rank-0 progress (all ranks) shows: a total of 0 leaves it the display.
  Progress progress("scan2d", use_distributed(c.dist) ? 0 : end - begin);
  const int nt = nthreads(c.threads);
  Tally tally;
  DistributedRun run;
  run.identity = identity;
  run.what = "scan2d";
  run.where = [&](long long k) {
    return "at " + c.param.name + " = " + format_double(c.param.value(k / n2)) + ", " + c.param2.name + " = " +
           format_double(c.param2.value(k % n2)) + " (grid index " + std::to_string(k) + ")";
  };
  run_rows(
      begin, end, nt, c.dist, run,
      [&](long long k, Slot& sl) {
        const long long i1 = k / n2, i2 = k % n2;
        const double v1 = c.param.value(i1), v2 = c.param2.value(i2);
        const std::vector<Assignment> sets = sets_with(sets_with(c.sets, c.param.name, v1), c.param2.name, v2);
        const M map = std::get<M>(maps::make_map(c.system, sets));
        const Evaluation<M> e = evaluate(map, x0, c.orbit, &c.lyap);
        progress.advance();
        sl.tally.add(e.status, e.message.empty() ? e.message
                                                 : "at " + c.param.name + " = " + format_double(v1) + ", " +
                                                       c.param2.name + " = " + format_double(v2) + ": " + e.message);
        std::string& r = sl.rows;
        std::string& s = sl.orows;
        // A blank line before each new outer value (gnuplot's grid blocks); the rule depends
        // only on the global index, so shards concatenate to the unsharded file.
        if (i2 == 0 && k > 0) {
          r += '\n';
          s += '\n';
        }
        append_double(s, v1);
        s += ' ';
        append_double(s, v2);
        s += ' ';
        append_int(s, code(e.status));
        s += ' ';
        append_int(s, e.status == Status::ok ? e.orb.period : 0);
        s += ' ';
        append_int(s, e.iterations);
        s += '\n';
        if (e.status != Status::ok) return;
        append_double(r, v1);
        r += ' ';
        append_double(r, v2);
        r += ' ';
        append_int(r, e.orb.period);
        append_values(r, e.ly.exponents);
        append_values(r, e.ly.standard_errors);
        r += '\n';
      },
      out, status_out, tally);
  return tally;
}
}  // namespace

SweepSummary run_scan2d(const ScanConfig& c, Provenance base, AtomicFile& out, AtomicFile* status) {
  validate(c);
  const SystemInfo& entry = maps::find_map(c.system);
  describe_system(c.system, c.sets, {&c.param, &c.param2}, base);
  base.add("param " + c.param.name, c.param.to_string() + " (" + std::string(to_string(c.param.scale)) + ", outer)");
  base.add("param2 " + c.param2.name, c.param2.to_string() + " (" + std::string(to_string(c.param2.scale)) + ", inner)");
  base.add("ic", c.ic.empty() ? join_numbers(entry.default_ic) + " (default)" : join_numbers(c.ic));
  describe_options("", c.orbit, base);
  describe_options("lyapunov_", c.lyap, base);
  if (!c.shard.whole()) base.add("shard", shard_text(c.shard, c.param.count * c.param2.count));
  status_legend(base);
  base.note("rows: one per grid cell whose orbit has status ok (others: see the status file); blank line between outer values");
  const std::string header = table_header(base, scan_columns(c));
  out.write(header);
  if (status) status->write(table_header(base, {c.param.name, c.param2.name, "status", "period", "iterations"}));
  const Tally t = run_typed_on_files(c.system, c.sets, c.shard, out, status, [&](auto type) {
    return scan_typed<typename decltype(type)::type>(c, entry, out, status, header);
  });
  return to_summary(t);
}

}  // namespace tapdyn::app
