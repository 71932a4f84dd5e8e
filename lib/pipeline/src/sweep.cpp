// SPDX-License-Identifier: MIT
#include "tapdyn/pipeline/sweep.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <exception>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/placement.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "common.hpp"
#include "ordered_parallel.hpp"

namespace tapdyn::pipeline {

namespace {

using namespace detail;
using maps::AnyMap;
using maps::MapInfo;

void append_int(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}


std::vector<Assignment> sets_with(const std::vector<Assignment>& sets, const std::string& name, double v) {
  std::vector<Assignment> out = sets;
  out.push_back({name, v});
  return out;
}

void validate_common(const std::string& system, const std::vector<Assignment>& sets,
                     const std::vector<const ParamRange*>& params) {
  const MapInfo& entry = maps::find_map(system);
  for (const ParamRange* p : params) {
    if (!maps::has_parameter(entry, p->name)) {
      // make_map names the known parameters.
      (void)maps::make_map(system, std::vector<Assignment>{{p->name, p->from}});
    }
    for (const auto& s : sets) {
      if (s.name == p->name) {
        throw InvalidArgument("parameter '" + p->name + "' is both swept (--param) and fixed (--set); give one");
      }
    }
    // Grid endpoints must be valid values (intervals are convex, so the whole grid is).
    (void)maps::make_map(system, sets_with(sets, p->name, p->from));
    (void)maps::make_map(system, sets_with(sets, p->name, p->to));
  }
  if (params.size() == 2 && params[0]->name == params[1]->name) {
    throw InvalidArgument("--param and --param2 both name '" + params[0]->name + "'; scan two different parameters");
  }
  (void)maps::make_map(system, sets);
}


std::string join_numbers(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

/// System, --set values, and every resolved map parameter at the grid's first point (so a
/// sweep over a physical parameter still records the derived map parameters there).
void describe_system(const std::string& system, const std::vector<Assignment>& sets,
                     const std::vector<const ParamRange*>& swept, Provenance& p) {
  const MapInfo& entry = maps::find_map(system);
  p.add("system", entry.name + " (" + entry.source + ")");
  for (const auto& s : sets) p.add("set " + s.name, s.value);
  std::vector<Assignment> first = sets;
  for (const ParamRange* r : swept) first.push_back({r->name, r->from});
  for (const auto& a : maps::parameters(maps::make_map(system, first))) {
    bool is_swept = false;
    for (const ParamRange* r : swept) is_swept = is_swept || r->name == a.name;
    if (!is_swept) p.add("parameter " + a.name + (swept.empty() ? "" : " (at the grid start)"), a.value);
  }
}


std::string shard_text(const Shard& s, long long size) {
  return std::to_string(s.index) + "/" + std::to_string(s.count) + " (grid indices " +
         std::to_string(s.begin(size)) + ".." + std::to_string(s.end(size) - 1) + " of " + std::to_string(size) + ")";
}

void status_legend(Provenance& p) {
  p.note("status codes: 0 ok, 1 escaped, 2 non_finite, 3 not_converged; period 0: none up to max_period");
}

int nthreads(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

/// Initial conditions of grid point `grid_index`, as map states.
template <class State>
std::vector<State> point_ics(const SweepConfig& c, const MapInfo& entry, long long grid_index) {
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

/// An orbit and, if asked and the orbit is ok, the Lyapunov spectrum from its final state,
/// with the combined status, message and iteration count (shared by sweeps and scans).
template <class M>
struct Evaluation {
  analysis::OrbitResult<state_t<M>> orb;
  analysis::LyapunovResult ly;
  Status status = Status::not_run;
  std::string message;
  long long iterations = 0;
};
template <class M>
Evaluation<M> evaluate(const M& map, const state_t<M>& x0, const analysis::OrbitOptions& orbit,
                       const analysis::LyapunovOptions* lyap) {
  Evaluation<M> e;
  e.orb = analysis::orbit(map, x0, orbit);
  e.status = e.orb.status;
  e.message = e.orb.message;
  e.iterations = e.orb.iterations;
  if (e.status == Status::ok && lyap) {
    e.ly = analysis::lyapunov_spectrum(map, e.orb.final_state, *lyap);
    e.iterations += e.ly.iterations;
    if (e.ly.status != Status::ok) {
      e.status = e.ly.status;
      e.message = "Lyapunov exponent: " + e.ly.message;
    }
  }
  return e;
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
  for (int i = 0; i < x0.size(); ++i) {
    orbit_rows += ' ';
    append_double(orbit_rows, x0(i));
  }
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
    for (int i = 0; i < ly.exponents.size(); ++i) {
      tail += ' ';
      append_double(tail, ly.exponents(i));
    }
    for (int i = 0; i < ly.standard_errors.size(); ++i) {
      tail += ' ';
      append_double(tail, ly.standard_errors(i));
    }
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
    for (int i = 0; i < x.size(); ++i) {
      rows += ' ';
      append_double(rows, x(i));
    }
    rows += tail;
  }
}

template <class M>
Tally sweep_typed(const SweepConfig& c, const MapInfo& entry, AtomicFile& points, AtomicFile* orbits,
                  bool show_progress) {
  using State = state_t<M>;
  const long long size = c.param.count;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  const long long n_local = end - begin;
  auto grid_index = [&](long long k) { return c.descending ? size - 1 - k : k; };
  Progress progress("sweep " + c.param.name, n_local, show_progress && ::isatty(STDERR_FILENO) == 1);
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
  ordered_parallel(
      begin, end, nt,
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
      [&](const Slot& sl) {
        points.write(sl.rows);
        if (orbits) orbits->write(sl.orows);
        tally.merge(sl.tally);
      });
  return tally;
}

SweepSummary to_summary(const Tally& t) {
  return SweepSummary{t.orbits, t.ok, t.escaped, t.non_finite, t.first_failure};
}

std::vector<std::string> orbit_columns(const std::string& param, const MapInfo& entry) {
  std::vector<std::string> cols{param, "ic"};
  for (const auto& v : entry.variables) cols.push_back("ic_" + v);
  cols.insert(cols.end(), {"status", "period", "iterations"});
  return cols;
}

}  // namespace

void validate(const SweepConfig& c) {
  validate_common(c.system, c.sets, {&c.param});
  const MapInfo& entry = maps::find_map(c.system);
  for (const auto& ic : c.ics) check_ic(entry, ic);
  if (c.random_ics < 0) throw InvalidArgument("random_ics = " + std::to_string(c.random_ics) + "; must be >= 0");
  analysis::validate(c.orbit);
  if (c.lyapunov) analysis::validate(c.lyap, static_cast<int>(entry.variables.size()));
  if (c.threads < 0) throw InvalidArgument("threads = " + std::to_string(c.threads) + "; must be >= 0 (0: all cores)");
  if (c.warm_start && !c.shard.whole()) {
    throw InvalidArgument("--warm-start makes each grid value start from the previous one, so the grid cannot be "
                          "split with --shard; run it whole");
  }
  if (c.shard.count > c.param.count) {
    throw InvalidArgument("--shard " + std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count) +
                          ": more shards than grid values (" + std::to_string(c.param.count) + ")");
  }
}

std::vector<std::string> sweep_columns(const SweepConfig& c) {
  const MapInfo& entry = maps::find_map(c.system);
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
  const MapInfo& entry = maps::find_map(c.system);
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
  points.write(table_header(base, sweep_columns(c)));
  if (orbits) orbits->write(table_header(base, orbit_columns(c.param.name, entry)));
  const AnyMap proto = maps::make_map(c.system, c.sets);
  const Tally t = std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        return sweep_typed<M>(c, entry, points, orbits, show_progress);
      },
      proto);
  return to_summary(t);
}

// ---------------------------------------------------------------------------------------
// Two-parameter scans

void validate(const ScanConfig& c) {
  validate_common(c.system, c.sets, {&c.param, &c.param2});
  const MapInfo& entry = maps::find_map(c.system);
  if (!c.ic.empty()) check_ic(entry, c.ic);
  analysis::validate(c.orbit);
  analysis::validate(c.lyap, static_cast<int>(entry.variables.size()));
  if (c.threads < 0) throw InvalidArgument("threads = " + std::to_string(c.threads) + "; must be >= 0 (0: all cores)");
  const long long size = c.param.count * c.param2.count;
  if (c.shard.count > size) throw InvalidArgument("--shard: more shards than grid cells");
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
Tally scan_typed(const ScanConfig& c, const MapInfo& entry, AtomicFile& out, AtomicFile* status_out) {
  using State = state_t<M>;
  const long long n2 = c.param2.count;
  const long long size = c.param.count * n2;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  State x0;
  const std::vector<double>& ic = c.ic.empty() ? entry.default_ic : c.ic;
  for (int i = 0; i < x0.size(); ++i) x0(i) = ic[static_cast<std::size_t>(i)];
  Progress progress("scan2d", end - begin);
  const int nt = nthreads(c.threads);
  Tally tally;
  ordered_parallel(
      begin, end, nt,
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
        for (int i = 0; i < e.ly.exponents.size(); ++i) {
          r += ' ';
          append_double(r, e.ly.exponents(i));
        }
        for (int i = 0; i < e.ly.standard_errors.size(); ++i) {
          r += ' ';
          append_double(r, e.ly.standard_errors(i));
        }
        r += '\n';
      },
      [&](const Slot& sl) {
        out.write(sl.rows);
        if (status_out) status_out->write(sl.orows);
        tally.merge(sl.tally);
      });
  return tally;
}
}  // namespace

SweepSummary run_scan2d(const ScanConfig& c, Provenance base, AtomicFile& out, AtomicFile* status) {
  validate(c);
  const MapInfo& entry = maps::find_map(c.system);
  describe_system(c.system, c.sets, {&c.param, &c.param2}, base);
  base.add("param " + c.param.name, c.param.to_string() + " (" + std::string(to_string(c.param.scale)) + ", outer)");
  base.add("param2 " + c.param2.name, c.param2.to_string() + " (" + std::string(to_string(c.param2.scale)) + ", inner)");
  base.add("ic", c.ic.empty() ? join_numbers(entry.default_ic) + " (default)" : join_numbers(c.ic));
  describe_options("", c.orbit, base);
  describe_options("lyapunov_", c.lyap, base);
  if (!c.shard.whole()) base.add("shard", shard_text(c.shard, c.param.count * c.param2.count));
  status_legend(base);
  base.note("rows: one per grid cell whose orbit has status ok (others: see the status file); blank line between outer values");
  out.write(table_header(base, scan_columns(c)));
  if (status) status->write(table_header(base, {c.param.name, c.param2.name, "status", "period", "iterations"}));
  const AnyMap proto = maps::make_map(c.system, c.sets);
  const Tally t = std::visit(
      [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        return scan_typed<M>(c, entry, out, status);
      },
      proto);
  return to_summary(t);
}

// ---------------------------------------------------------------------------------------
// Merging shards

namespace {

/// Splits a command line produced by shell_join back into words.
std::vector<std::string> shell_split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool in_word = false, quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (quoted) {
      if (ch == '\'') quoted = false;
      else cur += ch;
    } else if (ch == '\'') {
      quoted = true;
      in_word = true;
    } else if (ch == '\\' && i + 1 < s.size()) {
      cur += s[++i];
      in_word = true;
    } else if (ch == ' ') {
      if (in_word) out.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      cur += ch;
      in_word = true;
    }
  }
  if (in_word) out.push_back(cur);
  return out;
}

/// The command without its --shard option and with its output replaced by `output`.
std::string unsharded_command(const std::string& cmd, const std::string& output) {
  const auto words = shell_split(cmd);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "--shard") { ++i; continue; }
    if (w.rfind("--shard=", 0) == 0) continue;
    if ((w == "-o" || w == "--output") && i + 1 < words.size()) {
      out.push_back(w);
      out.push_back(output);
      ++i;
      continue;
    }
    if (w.rfind("--output=", 0) == 0) { out.push_back("--output=" + output); continue; }
    if (w.rfind("-o", 0) == 0 && w.size() > 2 && w[2] != '-') { out.push_back("-o" + output); continue; }
    out.push_back(w);
  }
  return shell_join(out);
}

struct ShardFile {
  std::string path;
  TableText text;
  long long index = 0, count = 0;
};

}  // namespace

void merge_shards(const std::vector<std::string>& inputs, AtomicFile& out) {
  if (inputs.empty()) throw InvalidArgument("merge needs at least one shard file");
  std::vector<ShardFile> files;
  for (const auto& path : inputs) {
    ShardFile f{path, read_table_text(path), 0, 0};
    for (const auto& line : f.text.header) {
      if (line.rfind("shard = ", 0) == 0) {
        const std::string spec = line.substr(8, line.find(' ', 8) - 8);
        const Shard s = parse_shard(spec, "shard line of '" + path + "'");
        f.index = s.index;
        f.count = s.count;
      }
    }
    if (f.count == 0) throw InvalidArgument("'" + path + "' has no 'shard = K/N' line; it is not a shard of a sweep");
    files.push_back(std::move(f));
  }
  std::sort(files.begin(), files.end(), [](const ShardFile& a, const ShardFile& b) { return a.index < b.index; });
  const long long n = files.front().count;
  auto comparable = [](const TableText& t) {
    std::vector<std::string> lines;
    for (const auto& l : t.header)
      if (l.rfind("shard = ", 0) != 0 && l.rfind("command: ", 0) != 0) lines.push_back(l);
    return lines;
  };
  const auto ref = comparable(files.front().text);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const ShardFile& f = files[i];
    if (f.count != n) {
      throw InvalidArgument("'" + f.path + "' is shard " + std::to_string(f.index) + "/" + std::to_string(f.count) +
                            " but '" + files.front().path + "' is one of " + std::to_string(n));
    }
    if (i > 0 && f.index == files[i - 1].index) {
      throw InvalidArgument("shard " + std::to_string(f.index) + "/" + std::to_string(n) + " given twice ('" +
                            files[i - 1].path + "', '" + f.path + "')");
    }
    if (comparable(f.text) != ref || f.text.columns != files.front().text.columns) {
      throw InvalidArgument("'" + f.path + "' and '" + files.front().path +
                            "' come from different runs (their headers differ beyond the shard line)");
    }
  }
  if (static_cast<long long>(files.size()) != n) {
    std::string missing;
    long long expect = 1;
    for (const auto& f : files) {
      for (; expect < f.index; ++expect) missing += (missing.empty() ? "" : ", ") + std::to_string(expect);
      expect = f.index + 1;
    }
    for (; expect <= n; ++expect) missing += (missing.empty() ? "" : ", ") + std::to_string(expect);
    throw InvalidArgument("shards " + missing + " of " + std::to_string(n) + " are missing");
  }
  std::string header;
  for (const auto& l : files.front().text.header) {
    if (l.rfind("shard = ", 0) == 0) continue;
    if (l.rfind("command: ", 0) == 0) {
      header += "# command: " + unsharded_command(l.substr(9), out.path()) + "\n";
      continue;
    }
    header += "# " + l + "\n";
  }
  header += "#";
  for (const auto& c : files.front().text.columns) header += " " + c;
  header += "\n";
  out.write(header);
  for (const auto& f : files) out.write(f.text.body);
}

}  // namespace tapdyn::pipeline
