// SPDX-License-Identifier: MIT
#include "tapdyn/app/dem_sweep.hpp"

#include <omp.h>

#include <bit>
#include <chrono>
#include <utility>
#include <cmath>
#include <type_traits>

#include "map_runs.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "rows.hpp"
#include "tapdyn/app/dem_run.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/dem/run.hpp"

namespace tapdyn::app {

namespace {

/// The DEM column stepped tap to tap, as an entry of the system catalogue (kind simulation):
/// `tapdyn systems` lists it and `tapdyn sweep --system dem-column` runs it. Its parameters are
/// the real-valued keys of a DEM case file (units cm, g, s), given with --case and --set.
[[maybe_unused]] const SystemInfo& dem_column_entry = SystemRegistry::instance().add(
    {.name = "dem-column", .kind = SystemKind::simulation,
     .description = "the DEM column (Walton-Braun contacts, leapfrog) stepped tap to tap; section variables per tap: "
                    "take-off, apex, impact (docs/methods/dem.md); parameters: the real-valued keys of --case FILE (cm, g, s)",
     .source = "Walton & Braun, J. Rheol. 30, 949 (1986); section events: this toolkit (issue 13)",
     .variables = {"com_y_start", "com_v_start", "rise", "v_takeoff", "phase_impact", "v_impact"}});

}  // namespace

void set_case_key(dem::DemCase& c, const std::string& key, double v) {
  bool found = false, real = false;
  visit_fields(c, [&](std::string_view name, auto& ref, const char*) {
    if (name != key) return;
    found = true;
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(ref)>, double>) {
      real = true;
      ref = v;
    }
  });
  if (!found) {
    std::string keys;
    for (const auto& k : dem::case_keys()) keys += (keys.empty() ? "" : ", ") + k;
    throw InvalidArgument("--param: unknown case key '" + key + "'; valid keys: " + keys);
  }
  if (!real) {
    std::string keys;
    dem::DemCase probe;
    visit_fields(probe, [&](std::string_view name, auto& ref, const char*) {
      if constexpr (std::is_same_v<std::remove_reference_t<decltype(ref)>, double>)
        keys += (keys.empty() ? "" : ", ") + std::string(name);
    });
    throw InvalidArgument("--param: case key '" + key + "' is not a real number; sweepable keys: " + keys);
  }
}

namespace {

dem::DemCase prepared(const dem::DemCase& base, long long taps) {
  dem::DemCase c = base;
  c.n_taps = taps;
  c.duration = c.tap_start + static_cast<double>(taps) / c.frequency;
  c.write_trajectories = false;
  c.write_com = false;
  c.write_energy = false;
  c.write_taps = true;
  return c;
}

void append_int(std::string& out, long long v) { out += std::to_string(v); }

}  // namespace

Eigen::VectorXd section_vector(const dem::TapSection& s) {
  Eigen::VectorXd x(6);
  x << s.com_y_start, s.com_v_start, s.took_off ? s.com_y_apex - s.com_y_start : 0.0, s.v_takeoff, s.phase_impact,
      s.v_impact;
  return x;
}

void validate(const DemSweepConfig& c) {
  if (c.base.floor != "periodic")
    throw InvalidArgument("case key floor = '" + c.base.floor + "'; a DEM column sweep needs floor = \"periodic\"");
  if (c.taps < 1) throw InvalidArgument("--taps = " + std::to_string(c.taps) + "; must be >= 1");
  if (c.transient < 0 || c.transient >= c.taps)
    throw InvalidArgument("--transient = " + std::to_string(c.transient) + "; must be in [0, taps = " +
                          std::to_string(c.taps) + ")");
  analysis::validate(c.period);
  if (c.threads < 0) throw InvalidArgument("threads = " + std::to_string(c.threads) + "; must be >= 0 (0: all cores)");
  if (c.shard.count > c.param.count)
    throw InvalidArgument("--shard " + std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count) +
                          ": more shards than grid values (" + std::to_string(c.param.count) + ")");
  for (double v : {c.param.from, c.param.to}) {
    dem::DemCase k = prepared(c.base, c.taps);
    set_case_key(k, c.param.name, v);
    (void)dem::build(k);  // names the key and its constraint
  }
}

DemColumnResult run_dem_column(const dem::DemCase& c, long long taps, long long transient,
                               const analysis::SequencePeriodOptions& period, double v0_shift) {
  const dem::DemCase k = prepared(c, taps);
  dem::DemSetup setup = dem::build(k);
  for (double& v : setup.v0) v += v0_shift;
  const dem::RunResult r = dem::run(setup.params, setup.y0, setup.v0, setup.options);
  DemColumnResult out;
  out.status = r.status;
  out.message = r.message;
  out.steps = r.steps;
  out.n_spheres = setup.params.n_spheres();
  out.wall_seconds = r.wall_seconds;
  if (r.status != Status::ok) return out;
  out.taps = r.taps;
  std::vector<Eigen::VectorXd> xs;
  for (const auto& s : out.taps)
    if (s.tap >= transient) xs.push_back(section_vector(s));
  out.period = analysis::sequence_period(xs, period);
  return out;
}

std::vector<std::string> dem_sweep_columns(const DemSweepConfig& c) {
  std::vector<std::string> cols{c.param.name, "status", "period"};
  for (const auto& s : dem_section_columns()) cols.push_back(s);
  return cols;
}

DemSweepSummary run_dem_sweep(const DemSweepConfig& c, Provenance base, AtomicFile& out) {
  validate(c);
  return run_validated_dem_sweep(c, std::move(base), out);
}

DemSweepSummary run_validated_dem_sweep(const DemSweepConfig& c, Provenance base, AtomicFile& out) {
  detail::describe_case(prepared(c.base, c.taps), base, "case ", c.param.name);
  base.add("system", std::string("dem-column (lib/dem: Walton-Braun column, section events per tap)"));
  base.add("param " + c.param.name, c.param.to_string() + " (" + std::string(to_string(c.param.scale)) + ")");
  base.add("taps", c.taps);
  base.add("transient", c.transient);
  base.add("max_period", static_cast<long long>(c.period.max_period));
  base.add("period_tolerance", c.period.tolerance);
  base.add("period_repeats", static_cast<long long>(c.period.repeats));
  if (!c.shard.whole()) {
    const long long size = c.param.count;
    base.add("shard", std::to_string(c.shard.index) + "/" + std::to_string(c.shard.count) + " (grid indices " +
                          std::to_string(c.shard.begin(size)) + ".." + std::to_string(c.shard.end(size) - 1) +
                          " of " + std::to_string(size) + ")");
  }
  base.note("status codes: 0 ok, 5 overlap_exceeded (one row of zeros); period of the section vectors "
            "(com_y_start, com_v_start, rise, v_takeoff, phase_impact, v_impact) after the transient, 0: none");
  dem_section_notes(base);
  const std::string header = table_header(base, dem_sweep_columns(c));
  out.write(header);

  const long long size = c.param.count;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  const int nt = detail::nthreads(c.threads);
  DemSweepSummary sum;
  if (!c.shard.whole()) out.start_digest();  // merge verifies the rows against the last line
  std::vector<DemColumnResult> results(static_cast<std::size_t>(end - begin));
  // Shown here for a plain run; over MPI rank 0's engine shows the chunks (and a worker's runs stay silent).
  Progress progress("sweep " + c.param.name + " (dem-column)", end - begin, !detail::use_distributed(c.dist));
  const auto compute = [&](long long k, detail::Slot& sl) {
        const double v = c.param.value(k);
        dem::DemCase kc = c.base;
        set_case_key(kc, c.param.name, v);
        DemColumnResult r = run_dem_column(kc, c.taps, c.transient, c.period);
        std::string prefix;
        append_double(prefix, v);
        prefix += ' ';
        append_int(prefix, code(r.status));
        prefix += ' ';
        append_int(prefix, r.period);
        prefix += ' ';
        if (r.status == Status::ok) {
          const std::string body = dem_section_rows(r.taps);
          std::size_t at = 0;
          while (at < body.size()) {
            const std::size_t nl = body.find('\n', at);
            sl.rows += prefix;
            sl.rows.append(body, at, nl - at + 1);
            at = nl + 1;
          }
        } else {
          sl.rows += prefix;
          for (std::size_t i = 0; i < dem_section_columns().size(); ++i) sl.rows += i ? " 0" : "0";
          sl.rows += '\n';
        }
        sl.tally.add(r.status, r.status == Status::ok ? std::string()
                                                       : "at " + c.param.name + " = " + format_double(v) + ": " + r.message);
        r.taps.clear();
        results[static_cast<std::size_t>(k - begin)] = std::move(r);
        progress.advance();
  };
  const auto write = [&](const std::string& rows, const detail::Tally& t) {
    out.write(rows);
    sum.values += t.orbits;
    sum.ok += t.ok;
    sum.failed += t.orbits - t.ok;
    if (sum.first_failure.empty()) sum.first_failure = t.first_failure;
  };
  const auto count = [&](const DemColumnResult& r) {
    sum.steps += r.steps;
    sum.particle_steps += r.steps * r.n_spheres;
    sum.compute_seconds += r.wall_seconds;
    sum.periods.push_back(r.period);
  };
  if (!detail::use_distributed(c.dist)) {
    detail::ordered_parallel<detail::MapRows>(begin, end, nt, compute,
                                              [&](const detail::Slot& sl) { write(sl.rows, sl.tally); });
    for (const auto& r : results) count(r);
  } else {
    // Over MPI ranks (or --resume): a chunk's payload is its rows and tally (as map sweeps)
    // followed by each value's period, steps, spheres and wall time (the run summary).
    detail::DistributedRun run;
    run.begin = begin;
    run.end = end;
    run.threads = nt;
    run.identity = header;
    run.what = "sweep";
    run.where = [&](long long k) {
      return "at " + c.param.name + " = " + format_double(c.param.value(k)) + " (grid index " + std::to_string(k) + ")";
    };
    detail::run_distributed(
        run, c.dist,
        [&](long long a, long long b) {
          detail::MapRows acc;
          detail::ordered_parallel<detail::MapRows>(
              a, b, nt,
              [&](long long k, detail::Slot& sl) {
                try {
                  compute(k, sl);
                } catch (const std::exception& e) {
                  throw Error(run.where(k) + ": " + e.what());
                }
              },
              [&](const detail::Slot& sl) {
                acc.rows += sl.rows;
                acc.tally.merge(sl.tally);
              });
          detail::PayloadWriter w;
          w.put(detail::serialize(acc));
          for (long long k = a; k < b; ++k) {
            const DemColumnResult& r = results[static_cast<std::size_t>(k - begin)];
            w.put(static_cast<std::int64_t>(r.period));
            w.put(static_cast<std::int64_t>(r.steps));
            w.put(static_cast<std::int64_t>(r.n_spheres));
            w.put(std::bit_cast<std::int64_t>(r.wall_seconds));
          }
          return std::move(w.bytes);
        },
        [&](std::string_view payload) {
          detail::PayloadReader rd{payload};
          const detail::MapRows m = detail::deserialize(rd.get_string());
          write(m.rows, m.tally);
          for (long long k = 0; k < m.tally.orbits; ++k) {
            DemColumnResult r;
            r.period = static_cast<int>(rd.get_int());
            r.steps = rd.get_int();
            r.n_spheres = rd.get_int();
            r.wall_seconds = std::bit_cast<double>(rd.get_int());
            count(r);
          }
        });
  }
  out.finish_digest();
  return sum;
}

void plot_dem_sweep(const std::string& data, const std::string& png, const std::string& title,
                    const std::string& param_label, long long transient) {
  // Columns: 1 PARAM, 2 status, 3 period, 4 tap, ..., com_y_start is 6, com_y_apex is 15; took off = outcome != 1 (col 8).
  std::string s = "set datafile commentschars '#'\n";
  s += "set title " + gnuplot_quote(title) + "\n";
  s += "set xlabel " + gnuplot_quote(param_label) + "\nset ylabel 'rise of the centre of mass per tap (cm)'\n";
  s += "set key off\nset autoscale xfix\n";
  s += "plot " + gnuplot_quote(data) + " using 1:(($2 == 0 && $4 >= " + std::to_string(transient) +
       " && $8 != 1) ? $15 - $6 : 1/0) with points pt 7 ps 0.4 lc rgb '#102040'\n";
  render_png(png, s, 1000, 650);
}

}  // namespace tapdyn::app
