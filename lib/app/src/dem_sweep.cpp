// SPDX-License-Identifier: MIT
#include "tapdyn/app/dem_sweep.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <type_traits>

#include "map_runs.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/dem/output.hpp"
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

/// Sets real-valued case key `key` to v; throws InvalidArgument if it is unknown or not a number.
void set_key(dem::DemCase& c, const std::string& key, double v) {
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
    set_key(k, c.param.name, v);
    (void)dem::build(k);  // names the key and its constraint
  }
}

DemColumnResult run_dem_column(const dem::DemCase& c, long long taps, long long transient,
                               const analysis::SequencePeriodOptions& period) {
  const dem::DemCase k = prepared(c, taps);
  const dem::DemSetup setup = dem::build(k);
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
  for (const auto& s : dem::section_columns()) cols.push_back(s);
  return cols;
}

DemSweepSummary run_dem_sweep(const DemSweepConfig& c, Provenance base, AtomicFile& out) {
  validate(c);
  dem::DemCase shown = prepared(c.base, c.taps);
  visit_fields(shown, [&](std::string_view name, auto& ref, const char*) {
    using T = std::remove_reference_t<decltype(ref)>;
    if (name == c.param.name) return;
    if constexpr (std::is_same_v<T, std::string>) base.add("case " + std::string(name), ref);
    else if constexpr (std::is_same_v<T, bool>) base.add("case " + std::string(name), std::string(ref ? "true" : "false"));
    else base.add("case " + std::string(name), ref);
  });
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
  dem::section_notes(base);
  out.write(table_header(base, dem_sweep_columns(c)));

  const long long size = c.param.count;
  const long long begin = c.shard.begin(size), end = c.shard.end(size);
  const int nt = detail::nthreads(c.threads);
  DemSweepSummary sum;
  if (!c.shard.whole()) out.start_digest();  // merge verifies the rows against the last line
  std::vector<DemColumnResult> results(static_cast<std::size_t>(end - begin));
  Progress progress("sweep " + c.param.name + " (dem-column)", end - begin);
  detail::ordered_parallel<detail::MapRows>(
      begin, end, nt,
      [&](long long k, detail::Slot& sl) {
        const double v = c.param.value(k);
        dem::DemCase kc = c.base;
        set_key(kc, c.param.name, v);
        DemColumnResult r = run_dem_column(kc, c.taps, c.transient, c.period);
        std::string prefix;
        append_double(prefix, v);
        prefix += ' ';
        append_int(prefix, code(r.status));
        prefix += ' ';
        append_int(prefix, r.period);
        prefix += ' ';
        if (r.status == Status::ok) {
          const std::string body = dem::section_rows(r.taps);
          std::size_t at = 0;
          while (at < body.size()) {
            const std::size_t nl = body.find('\n', at);
            sl.rows += prefix;
            sl.rows.append(body, at, nl - at + 1);
            at = nl + 1;
          }
        } else {
          sl.rows += prefix;
          for (std::size_t i = 0; i < dem::section_columns().size(); ++i) sl.rows += i ? " 0" : "0";
          sl.rows += '\n';
        }
        sl.tally.add(r.status, r.status == Status::ok ? std::string()
                                                       : "at " + c.param.name + " = " + format_double(v) + ": " + r.message);
        r.taps.clear();
        results[static_cast<std::size_t>(k - begin)] = std::move(r);
        progress.advance();
      },
      [&](const detail::Slot& sl) {
        out.write(sl.rows);
        sum.values += sl.tally.orbits;
        sum.ok += sl.tally.ok;
        sum.failed += sl.tally.orbits - sl.tally.ok;
        if (sum.first_failure.empty()) sum.first_failure = sl.tally.first_failure;
      });
  out.finish_digest();
  for (const auto& r : results) {
    sum.steps += r.steps;
    sum.particle_steps += r.steps * r.n_spheres;
    sum.compute_seconds += r.wall_seconds;
    sum.periods.push_back(r.period);
  }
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
