// SPDX-License-Identifier: MIT
// `tapdyn dem`: the DEM column's data files (one set per run), summary, pictures and backend.
#include "tapdyn/app/dem_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "rows.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

namespace {
std::string join(const std::string& dir, const char* name) { return (std::filesystem::path(dir) / name).string(); }
}  // namespace

dem::DemCase load_case(const CaseSource& s) {
  dem::DemCase c = s.case_file.empty() ? dem::DemCase{} : dem::load_case(s.case_file);
  for (const auto& a : s.sets) dem::apply_setting(c, a);
  return c;
}

const std::vector<std::string>& dem_files() {
  static const std::vector<std::string> names{"trajectories.dat", "com.dat",          "energy.dat",
                                              "taps.dat",         "trajectories.png", "ke.png"};
  return names;
}

std::vector<std::string> dem_section_columns() {
  return {"tap",           "t_start[s]",        "com_y_start[cm]", "com_v_start[cm/s]", "outcome",
          "chatters",      "t_takeoff[s]",      "com_y_takeoff[cm]", "v_takeoff[cm/s]", "floor_v_takeoff[cm/s]",
          "t_apex[s]",     "com_y_apex[cm]",    "impacted",        "t_impact[s]",       "phase_impact[1]",
          "v_impact[cm/s]", "floor_y_impact[cm]", "floor_v_impact[cm/s]"};
}

std::string dem_section_rows(const std::vector<dem::TapSection>& taps) {
  std::string body;
  for (const auto& t : taps)
    detail::append_row(body, {static_cast<double>(t.tap), t.t_start, t.com_y_start, t.com_v_start,
               static_cast<double>(code(t.outcome)), static_cast<double>(t.chatters), t.t_takeoff,
               t.com_y_takeoff, t.v_takeoff, t.floor_v_takeoff, t.t_apex, t.com_y_apex, t.impacted ? 1.0 : 0.0,
               t.t_impact, t.phase_impact, t.v_impact, t.floor_y_impact, t.floor_v_impact});
  return body;
}

void dem_section_notes(Provenance& p) {
  p.note("taps: Poincare-section events of the column per tap (docs/dem.md, 'Section events'); com = centre of mass");
  p.note("outcome: 0 flew (took off and landed before the next tap), 1 stayed (no take-off), 2 in_flight "
         "(still in flight at the next tap's start or the run's end)");
  p.note("take-off: first step of a floor-force-free interval lasting >= min_flight; impact: first floor contact "
         "after it; phase_impact = (t_impact - t_start)/T (T = 1/frequency; tau for a single tap)");
  p.note("event columns are 0 when took off/impacted did not happen (took off iff outcome != 1)");
}

void describe_dem(const dem::DemCase& c, const dem::RunResult& r, Provenance& p) {
  detail::describe_case(c, p);
  p.add("k2", c.k1 / (c.restitution * c.restitution));
  p.add("dt_paper_estimate", r.time_step.dt_paper);
  p.add("contact_time", r.time_step.contact_time);
  p.add("dt_chosen", r.time_step.dt);
  p.add("trial_worst_overlap", r.time_step.worst_overlap);
  p.add("worst_overlap", r.worst_overlap);
  p.add("overlap_limit", r.overlap_limit);
  p.add("steps", r.steps);
  p.add("status", std::string(to_string(r.status)));
  p.note("units: cm, g, s (forces dyn, energies erg); sphere 1 is the lowest");
  p.note("contact: Walton & Braun, J. Rheol. 30, 949 (1986); integrator: leapfrog, Blackmore et al. eqs. (2)-(3)");
}

void write_dem_outputs(const dem::DemCase& c, const dem::RunResult& r, const Provenance& base, OutputSet& set) {
  const std::size_t n = r.final_state.y.size();
  if (c.write_trajectories && !r.trajectories.empty()) {
    std::vector<std::string> cols{"t"};
    detail::numbered_columns(cols, "y_", n);
    detail::numbered_columns(cols, "v_", n);
    std::string body;
    const std::size_t width = 2 * n + 1;
    for (std::size_t i = 0; i + width <= r.trajectories.size(); i += width) {
      append_double(body, r.trajectories[i]);
      detail::append_values(body, &r.trajectories[i + 1], width - 1);
      body += '\n';
    }
    Provenance p = base;
    p.note("trajectories: sphere centres y_k (cm) and synchronous velocities v_k (cm/s) at the output times");
    set.write_table("trajectories.dat", p, cols, body);
  }
  if (c.write_com && !r.samples.empty()) {
    double ke_max = 0.0;
    for (const auto& s : r.samples) ke_max = std::max(ke_max, s.ke);
    std::string body;
    for (const auto& s : r.samples)
      detail::append_row(body, {s.t, s.floor_y, s.floor_v, s.com_y, s.com_v, s.ke, ke_max > 0.0 ? s.ke / ke_max : 0.0});
    Provenance p = base;
    p.add("ke_max", ke_max);
    p.note("com: floor position/velocity, centre of mass height/velocity, kinetic energy and KE/KE_max");
    set.write_table("com.dat", p, {"t", "floor_y", "floor_v", "com_y", "com_v", "ke", "ke_norm"}, body);
  }
  if (c.write_energy && !r.samples.empty()) {
    std::string body;
    for (const auto& s : r.samples)
      detail::append_row(body, {s.t, s.ke_leapfrog, s.pe, s.elastic, s.dissipated, s.floor_work, s.residual,
                 s.residual / std::abs(r.initial_energy), s.residual_sync / std::abs(r.initial_energy)});
    Provenance p = base;
    p.add("initial_energy", r.initial_energy);
    p.note("audit: ke_leapfrog + pe + elastic + dissipated = initial_energy + floor_work + residual (erg)");
    p.note("ke_leapfrog = sum m v(i-1/2) v(i+1/2)/2 makes the audit exact; rel_residual_sync uses sum m v(i)^2/2 (O(dt^2))");
    set.write_table("energy.dat", p,
                {"t", "ke_leapfrog", "pe", "elastic", "dissipated", "floor_work", "residual", "rel_residual",
                 "rel_residual_sync"},
                body);
  }
  if (c.write_taps) {
    Provenance p = base;
    dem_section_notes(p);
    set.write_table("taps.dat", p, dem_section_columns(), dem_section_rows(r.taps));
  }
}

std::string dem_summary(const dem::DemCase& c, const dem::RunResult& r) {
  std::string s;
  auto line = [&s](const std::string& k, const std::string& v) { s += k + ": " + v + "\n"; };
  line("case", c.title);
  line("spheres", std::to_string(c.n_spheres) + " (d = " + format_double(c.diameter) + " cm, rho = " +
                      format_double(c.density) + " g/cm^3, e = " + format_double(c.restitution) + ", K1 = " +
                      format_double(c.k1) + " dyn/cm)");
  line("floor", c.floor + " (a = " + format_double(c.amplitude) + " cm, tau = " + format_double(c.tap_duration) +
                    " s, t0 = " + format_double(c.tap_start) + " s, f = " + format_double(c.frequency) + " Hz)");
  line("time step", "dt = " + format_double(r.time_step.dt) + " s (paper estimate " +
                        format_double(r.time_step.dt_paper) + " s, contact " +
                        format_double(r.time_step.contact_time / r.time_step.dt) + " steps, " +
                        std::to_string(r.time_step.refinements) + " halvings)");
  line("worst overlap", format_double(r.worst_overlap) + " cm = " + format_double(r.worst_overlap / c.diameter) +
                            " d at " + r.worst_contact + " (limit " + format_double(r.overlap_limit) + " cm)");
  line("steps", std::to_string(r.steps) + " in " + format_double(r.wall_seconds) + " s (" +
                    format_double(r.particle_steps_per_second()) + " particle-steps/s)");
  if (!r.samples.empty()) {
    double worst = 0.0, rise = -1e300;
    for (const auto& x : r.samples) {
      worst = std::max(worst, std::abs(x.residual));
      rise = std::max(rise, x.com_y);
    }
    line("energy audit", "max |residual| / E0 = " + format_double(worst / std::abs(r.initial_energy)));
    line("centre of mass", "start " + format_double(r.samples.front().com_y) + " cm, max " + format_double(rise) +
                               " cm");
  }
  {
    long long counts[3] = {0, 0, 0};
    for (const auto& t : r.taps) ++counts[code(t.outcome)];
    line("taps recorded", std::to_string(r.taps.size()) + " (flew " + std::to_string(counts[0]) + ", stayed " +
                              std::to_string(counts[1]) + ", in flight at the next tap " + std::to_string(counts[2]) + ")");
  }
  line("status", std::string(to_string(r.status)) + (r.status == Status::ok ? "" : ": " + r.message));
  return s;
}

std::vector<std::string> plot_dem_outputs(const dem::DemCase& c, const dem::RunResult& r, const std::string& dir) {
  std::vector<std::string> written;
  const std::size_t n = r.final_state.y.size();
  const std::string traj = join(dir, "trajectories.dat"), com = join(dir, "com.dat");
  std::string arrows;
  for (const auto& t : r.taps)
    arrows += "set arrow from " + format_double(t.t_start) + ", graph 0.06 to " + format_double(t.t_start) +
              ", graph 0 lc rgb '#b02020' lw 2\n";
  if (c.write_trajectories && std::filesystem::exists(traj)) {
    std::string s = "set datafile commentschars '#'\n";
    s += "set title " + gnuplot_quote(c.title + ": sphere centres y_k(t)") + "\n";
    s += "set xlabel 't (s)'\nset ylabel 'y (cm)'\nset key off\nset autoscale xfix\n" + arrows;
    s += "plot for [k=2:" + std::to_string(n + 1) + "] " + gnuplot_quote(traj) +
         " using 1:k with lines lw 1 lc rgb '#102040'";
    if (c.write_com && std::filesystem::exists(com))
      s += ", " + gnuplot_quote(com) + " using 1:2 with lines lw 2 lc rgb '#b02020'";
    s += "\n";
    written.push_back(join(dir, "trajectories.png"));
    render_png(written.back(), s, 1000, 800);
  }
  if (c.write_com && std::filesystem::exists(com)) {
    std::string s = "set datafile commentschars '#'\n";
    s += "set title " + gnuplot_quote(c.title + ": normalised kinetic energy KE/KE_{max}") + "\n";
    s += "set xlabel 't (s)'\nset ylabel 'KE / KE_{max}'\nset key off\nset yrange [0:1.05]\nset autoscale xfix\n" + arrows;
    s += "plot " + gnuplot_quote(com) + " using 1:7 with lines lw 1.5 lc rgb '#102040'\n";
    written.push_back(join(dir, "ke.png"));
    render_png(written.back(), s, 1000, 600);
  }
  return written;
}

RunReport run_dem(const DemOptions& o) {
  const dem::DemCase c = load_case(o.source);
  const dem::DemSetup setup = dem::build(c);
  if (o.plot) require_gnuplot();
  // Check the directory before the run; create it only after a successful one.
  check_output_directory(o.dir);
  dem::RunOptions opt = setup.options;
  opt.progress = o.progress;
  const dem::RunResult r = dem::run(setup.params, setup.y0, setup.v0, opt);
  RunReport report;
  report.text = dem_summary(c, r);
  report.status = r.status;
  if (r.status != Status::ok) {
    report.message = "error: " + r.message + "; nothing written";
    return report;
  }
  Provenance p{"dem", o.command_line, {}, {}};
  describe_dem(c, r, p);
  detail::write_set(
      report, o.dir, dem_files(), [&](OutputSet& set) { write_dem_outputs(c, r, p, set); }, o.plot,
      [&] { return plot_dem_outputs(c, r, o.dir); });
  return report;
}

}  // namespace tapdyn::app
