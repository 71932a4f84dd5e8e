// SPDX-License-Identifier: MIT
#pragma once
// What map sweeps and two-parameter scans share (private to lib/app): validation of the grid
// against the catalogue, the provenance of the system, orbit tallies, and one evaluation
// (orbit + Lyapunov) of a map from one initial condition.
#include <charconv>
#include <type_traits>
#include <string>
#include <vector>

#include "common.hpp"
#include "mpi_engine.hpp"
#include "ordered_parallel.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/app/sweep.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/maps/catalogue.hpp"

namespace tapdyn::app::detail {

inline void append_int(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

/// Appends " v_0 v_1 …" (shortest round-trip numbers) for the components of `x`.
template <class V>
void append_values(std::string& out, const V& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    out += ' ';
    append_double(out, x(i));
  }
}

inline std::vector<Assignment> sets_with(const std::vector<Assignment>& sets, const std::string& name, double v) {
  std::vector<Assignment> out = sets;
  out.push_back({name, v});
  return out;
}

inline void validate_common(const std::string& system, const std::vector<Assignment>& sets,
                     const std::vector<const ParamRange*>& params) {
  const SystemInfo& entry = maps::find_map(system);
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


inline std::string join_numbers(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

/// System, --set values, and every resolved map parameter at the grid's first point (so a
/// sweep over a physical parameter still records the derived map parameters there).
inline void describe_system(const std::string& system, const std::vector<Assignment>& sets,
                     const std::vector<const ParamRange*>& swept, Provenance& p) {
  const SystemInfo& entry = maps::find_map(system);
  add_system_line(entry, p);
  for (const auto& s : sets) add_assignment_line(s, p);
  std::vector<Assignment> first = sets;
  for (const ParamRange* r : swept) first.push_back({r->name, r->from});
  for (const auto& a : maps::parameters(maps::make_map(system, first))) {
    bool is_swept = false;
    for (const ParamRange* r : swept) is_swept = is_swept || r->name == a.name;
    if (!is_swept) p.add("parameter " + a.name + (swept.empty() ? "" : " (at the grid start)"), a.value);
  }
}


inline std::string shard_text(const Shard& s, long long size) {
  return std::to_string(s.index) + "/" + std::to_string(s.count) + " (grid indices " +
         std::to_string(s.begin(size)) + ".." + std::to_string(s.end(size) - 1) + " of " + std::to_string(size) + ")";
}

inline void status_legend(Provenance& p) {
  p.note("status codes: 0 ok, 1 escaped, 2 non_finite, 3 not_converged; period 0: none up to max_period");
}


struct Tally {
  long long orbits = 0, ok = 0, escaped = 0, non_finite = 0;
  std::string first_failure;
  void add(Status s, const std::string& msg) {
    ++orbits;
    if (s == Status::ok) ++ok;
    else if (s == Status::escaped) ++escaped;
    else ++non_finite;
    if (s != Status::ok && first_failure.empty()) first_failure = msg;
  }
  void merge(const Tally& t) {
    orbits += t.orbits;
    ok += t.ok;
    escaped += t.escaped;
    non_finite += t.non_finite;
    if (first_failure.empty()) first_failure = t.first_failure;
  }
};

/// Rows of one grid position (points file and per-orbit/status table) and its tally.
struct MapRows {
  std::string rows, orows;
  Tally tally;
  void clear() {
    rows.clear();
    orows.clear();
    tally = Tally{};
  }
};
using Slot = OrderedSlot<MapRows>;

inline std::string serialize(const MapRows& m) {
  PayloadWriter w;
  w.put(m.rows);
  w.put(m.orows);
  for (const long long v : {m.tally.orbits, m.tally.ok, m.tally.escaped, m.tally.non_finite}) w.put(static_cast<std::int64_t>(v));
  w.put(m.tally.first_failure);
  return std::move(w.bytes);
}
inline MapRows deserialize(std::string_view bytes) {
  PayloadReader r{bytes};
  MapRows m;
  m.rows = r.get_string();
  m.orows = r.get_string();
  m.tally.orbits = r.get_int();
  m.tally.ok = r.get_int();
  m.tally.escaped = r.get_int();
  m.tally.non_finite = r.get_int();
  m.tally.first_failure = r.get_string();
  return m;
}

/// The grid positions [begin, end) of a map run, in parallel, written in grid order to `out`
/// (rows) and `out2` (orows, if given): on this process's threads (ordered_parallel), or, under
/// MPI or with --resume, over the ranks (mpi_engine), with the same bytes. `run` carries the
/// run's identity (file header) and `where(k)` names a position in error messages.
template <class Compute>
void run_rows(long long begin, long long end, int nt, const distributed::Options& dist, DistributedRun run,
              Compute&& compute, AtomicFile& out, AtomicFile* out2, Tally& tally) {
  if (!use_distributed(dist)) {
    ordered_parallel<MapRows>(begin, end, nt, compute, [&](const Slot& sl) {
      out.write(sl.rows);
      if (out2) out2->write(sl.orows);
      tally.merge(sl.tally);
    });
    return;
  }
  run.begin = begin;
  run.end = end;
  run.threads = nt;
  run_distributed(
      run, dist,
      [&](long long a, long long b) {
        MapRows acc;
        ordered_parallel<MapRows>(
            a, b, nt,
            [&](long long k, Slot& sl) {
              try {
                compute(k, sl);
              } catch (const std::exception& e) {
                throw Error(run.where(k) + ": " + e.what());
              }
            },
            [&](const Slot& sl) {
              acc.rows += sl.rows;
              acc.orows += sl.orows;
              acc.tally.merge(sl.tally);
            });
        return serialize(acc);
      },
      [&](std::string_view payload) {
        const MapRows m = deserialize(payload);
        out.write(m.rows);
        if (out2) out2->write(m.orows);
        tally.merge(m.tally);
      });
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

/// Runs `typed(std::type_identity<M>{})` for the type M of catalogue map `system` with `sets`
/// (one std::visit, outside the hot loops) between the digest marks of a shard's files: a
/// shard's body ends in a line with its row count and hash, which merge verifies.
template <class Typed>
Tally run_typed_on_files(const std::string& system, const std::vector<Assignment>& sets, const Shard& shard,
                         AtomicFile& out, AtomicFile* second, Typed&& typed) {
  if (!shard.whole()) {
    out.start_digest();
    if (second) second->start_digest();
  }
  const Tally t = std::visit([&](const auto& m) { return typed(std::type_identity<std::decay_t<decltype(m)>>{}); },
                             maps::make_map(system, sets));
  out.finish_digest();
  if (second) second->finish_digest();
  return t;
}

inline SweepSummary to_summary(const Tally& t) {
  return SweepSummary{t.orbits, t.ok, t.escaped, t.non_finite, t.first_failure};
}

}  // namespace tapdyn::app::detail
