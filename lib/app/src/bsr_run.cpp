// SPDX-License-Identifier: MIT
// `tapdyn bsr`: a DEM case as a BSR run (either scheme), its data files, summary and backend.
#include "tapdyn/app/bsr_run.hpp"

#include <cmath>
#include <filesystem>

#include "rows.hpp"
#include "bsr_budget.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

BsrCaseSetup build_bsr_case(const dem::DemCase& c, const BsrCaseOptions& o) {
  if (c.duration > 0.0 && c.output_interval > 0.0)  // else the validation below names the key
    require_output_times(c, o.scheme == BsrScheme::lagrangian ? bsr::lagrangian::RunOptions{}.max_steps
                                                              : bsr::RunOptions{}.max_steps);
  require_memory(memory_estimate(c, o), "--height = " + format_double(o.height) + " cm, --cells-per-radius = " +
                                            std::to_string(o.cells_per_radius) + " (" + format_double(grid_cells(c, o)) +
                                            " cells) and " + dem::size_keys(c));
  dem::DemCase checked = c;  // the DEM's validation of every key, not its memory: no DEM run here
  checked.write_trajectories = checked.write_com = checked.write_energy = false;
  const dem::DemSetup d = dem::build(checked);
  if (c.initial_gap != 0.0)
    throw InvalidArgument("initial_gap = " + format_double(c.initial_gap) +
                          "; the BSR model starts from a packed column at rest: must be 0");
  BsrCaseSetup s;
  s.scheme = o.scheme;
  s.m0_given = o.m0 > 0.0;
  s.n_spheres = c.n_spheres;
  bsr::BsrParams& p = s.params;
  detail::copy_case_physics(c, p);
  p.floor = d.params.floor;
  p.cells_per_radius = o.cells_per_radius;
  p.dissipation_velocity = o.dissipation_velocity;
  if (!(o.height >= 0.0 && std::isfinite(o.height)))
    throw InvalidArgument("height = " + format_double(o.height) + "; must be a finite value >= 0 (0: N d + 2 cm)");
  p.height = o.height > 0.0 ? o.height : static_cast<double>(c.n_spheres) * c.diameter + 2.0;
  p.m0 = o.m0 > 0.0 ? o.m0 : bsr::hydrostatic_m0(p, c.n_spheres);
  if (o.m0 < 0.0) throw InvalidArgument("m0 = " + format_double(o.m0) + "; must be >= 0 (0: hydrostatic)");
  s.options.duration = c.duration;
  s.options.output_interval = c.output_interval;
  // Courant 0: the scheme's default (Eulerian 0.5; Lagrangian 0.25, docs/bsr.md: at 0.5 a column
  // bouncing on a stiff wall gained energy through the contact switching).
  s.options.courant = o.courant > 0.0 ? o.courant : (o.scheme == BsrScheme::lagrangian ? 0.25 : 0.5);
  if (o.courant < 0.0) throw InvalidArgument("courant = " + format_double(o.courant) + "; must be in (0, 1] (0: the scheme's default)");
  bsr::validate(s.options);
  if (o.scheme == BsrScheme::lagrangian) {
    bsr::lagrangian::Params& l = s.lparams;
    l.n_spheres = c.n_spheres;
    detail::copy_case_physics(c, l);
    l.closure = o.closure;
    l.cells_per_sphere = o.cells_per_sphere;
    l.dissipation_velocity = o.dissipation_velocity;
    l.floor_motion = d.params.floor;
    l.m0 = o.m0 > 0.0 ? o.m0 : (o.closure == bsr::lagrangian::Closure::kernel ? bsr::lagrangian::hydrostatic_m0(l) : 1.0);
    bsr::lagrangian::validate(l);
    p.m0 = l.m0;
    s.linitial = bsr::lagrangian::initial_state(l);
    require_work(c, bsr::lagrangian::time_step(l, s.linitial, s.options.courant), bsr::lagrangian::RunOptions{}.max_steps);
    if (o.closure == bsr::lagrangian::Closure::kernel && o.relax) {
      s.lrelax = bsr::lagrangian::relax(l, s.linitial);
      if (s.lrelax.status == Status::non_finite)
        throw InvalidArgument("m0 = " + format_double(l.m0) + ": the static column does not relax; choose another m0");
      s.linitial = s.lrelax.state;
    }
    return s;
  }
  s.initial = bsr::initial_state(p, c.n_spheres);
  require_work(c, bsr::max_time_step(s.initial, p, s.options.courant), s.options.max_steps);
  if (o.relax) {
    s.relaxation = bsr::relax_column(p, s.initial, bsr::RelaxOptions{});
    if (s.relaxation.status == Status::non_finite)
      throw InvalidArgument("m0 = " + format_double(p.m0) + ": the static column does not relax (non-finite at t = " +
                            format_double(s.relaxation.time) + " s); choose another m0");
    s.initial = s.relaxation.state;
  }
  return s;
}

std::string to_string(BsrScheme s) { return s == BsrScheme::lagrangian ? "lagrangian" : "eulerian"; }
BsrScheme parse_bsr_scheme(const std::string& text, const std::string& what) {
  if (text == "lagrangian") return BsrScheme::lagrangian;
  if (text == "eulerian") return BsrScheme::eulerian;
  throw InvalidArgument(what + " = '" + text + "'; must be lagrangian or eulerian");
}

bsr::RunResult run_bsr_case(const BsrCaseSetup& s) {
  if (s.scheme == BsrScheme::eulerian) return bsr::run(s.params, s.initial, s.options);
  bsr::lagrangian::RunOptions o;
  o.duration = s.options.duration;
  o.output_interval = s.options.output_interval;
  o.courant = s.options.courant;
  const bsr::lagrangian::RunResult l = bsr::lagrangian::run(s.lparams, s.linitial, o);
  bsr::RunResult r;
  r.status = l.status;
  r.message = l.message;
  r.steps = l.steps;
  r.cells = l.cells;
  r.wall_seconds = l.wall_seconds;
  r.times = l.times;
  r.floor_y = l.floor_y;
  r.markers = l.centres;
  r.ke = l.ke;
  r.mass.assign(l.times.size(), static_cast<double>(s.lparams.n_spheres));
  r.events = l.events;
  return r;
}

void describe_bsr(const dem::DemCase& c, const BsrCaseSetup& s, const bsr::RunResult& r, Provenance& p) {
  detail::describe_case(c, p);
  p.add("bsr.scheme", to_string(s.scheme));
  if (s.scheme == BsrScheme::lagrangian) {
    p.add("bsr.closure", bsr::lagrangian::to_string(s.lparams.closure));
    p.add("bsr.cells_per_sphere", s.lparams.cells_per_sphere);
    p.add("bsr.m0", s.lparams.m0);
    p.add("bsr.courant", s.options.courant);
    p.add("bsr.dissipation_velocity", s.lparams.dissipation_velocity);
    p.add("bsr.sound_speed", s.lparams.sound_speed());
    if (s.lrelax.status != Status::not_run) {
      p.add("bsr.relax_status", std::string(to_string(s.lrelax.status)));
      p.add("bsr.relax_change_over_d", s.lrelax.change);
    }
    p.add("status", std::string(to_string(r.status)));
    p.add("message", r.message);
    p.add("steps", r.steps);
    p.note("BSR model in mass coordinates (velocity Verlet + split Walton-Braun impulses); docs/bsr.md");
    return;
  }
  p.add("bsr.m0", s.params.m0);
  p.add("bsr.cells_per_radius", s.params.cells_per_radius);
  p.add("bsr.cell", s.params.cell());
  p.add("bsr.height", s.params.height);
  detail::add_numbers(p, {{"bsr.courant", s.options.courant},
                          {"bsr.dissipation_velocity", s.params.dissipation_velocity},
                          {"bsr.hyperviscosity", s.params.hyperviscosity},
                          {"bsr.edge_fraction", s.params.edge_fraction},
                          {"bsr.vacuum_fraction", s.params.vacuum_fraction}});
  p.add("bsr.relax", std::string(s.relaxation.status == Status::not_run ? "false" : "true"));
  if (s.relaxation.status != Status::not_run) {
    p.add("bsr.relax_status", std::string(to_string(s.relaxation.status)));
    detail::add_numbers(p, {{"bsr.relax_time", s.relaxation.time},
                            {"bsr.relax_residual_velocity", s.relaxation.residual_velocity},
                            {"bsr.relax_profile_change", s.relaxation.profile_change},
                            {"bsr.relax_profile_interval", s.relaxation.profile_interval}});
  }
  p.add("status", std::string(to_string(r.status)));
  p.add("message", r.message);
  p.add("steps", r.steps);
  p.note("BSR model: D. Blackmore et al., eq. (8), in the floor frame; derivation in docs/bsr.md");
  p.note("SSP-RK3: C.-W. Shu and S. Osher, J. Comput. Phys. 77, 439 (1988)");
}

const std::vector<std::string>& bsr_files() {
  static const std::vector<std::string> names{"markers.dat", "energy.dat", "events.dat", "fields.dat"};
  return names;
}

std::vector<std::string> marker_columns(long long n_spheres) {
  std::vector<std::string> cols{"t", "floor_y"};
  detail::numbered_columns(cols, "y_", static_cast<std::size_t>(n_spheres));
  return cols;
}

std::string marker_rows(const bsr::RunResult& r, long long n_spheres) {
  const auto nk = static_cast<std::size_t>(n_spheres);
  std::string body;
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    append_double(body, r.times[i]);
    body += ' ';
    append_double(body, r.floor_y[i]);
    detail::append_values(body, &r.markers[i * nk], nk);
    body += '\n';
  }
  return body;
}

void write_bsr_outputs(const BsrCaseSetup& s, const bsr::RunResult& r, const Provenance& base, OutputSet& set) {
  const std::size_t nt = r.times.size();
  {
    Provenance p = base;
    p.note("markers.dat: Lagrangian markers dy/dt = u started at the sphere centres, lab frame (cm)");
    set.write_table("markers.dat", p, marker_columns(s.n_spheres), marker_rows(r, s.n_spheres));
  }
  {
    std::string body;
    for (std::size_t i = 0; i < nt; ++i) detail::append_row(body, {r.times[i], r.ke[i], r.mass[i]});
    Provenance p = base;
    p.note("energy.dat: lab kinetic energy (erg) and mass sum rho h (spheres)");
    set.write_table("energy.dat", p, {"t", "ke", "mass"}, body);
  }
  if (s.scheme == BsrScheme::lagrangian) {
    std::string body;
    for (const auto& e : r.events)
      detail::append_row(body, {static_cast<double>(e.tap), e.t_start, static_cast<double>(e.chatters), e.took_off ? 1.0 : 0.0,
                                e.t_takeoff, e.y_takeoff, e.v_takeoff, e.reached_apex ? 1.0 : 0.0, e.t_apex, e.y_apex,
                                e.landed ? 1.0 : 0.0, e.t_impact, e.y_impact, e.v_impact});
    Provenance p = base;
    p.note("events.dat: per tap, centre of mass at take-off (first zero floor force that lasts >= 5e-4 s, shorter "
           "separations are chatters), apex (highest point of that flight) and impact (first floor contact after "
           "it), the DEM's definitions; flags 1/0 say "
           "whether the event happened; t (s), y (cm, lab), v (cm/s); docs/bsr.md section 6");
    set.write_table("events.dat", p,
                    {"tap", "t_start", "chatters", "took_off", "t_takeoff", "y_takeoff", "v_takeoff", "reached_apex", "t_apex",
                     "y_apex", "landed", "t_impact", "y_impact", "v_impact"},
                    body);
  }
  if (!r.rho.empty()) {
    const auto nc = static_cast<std::size_t>(r.cells);
    std::string body;
    for (std::size_t i = 0; i < nt && (i + 1) * nc <= r.rho.size(); ++i) {
      for (std::size_t c = 0; c < nc; ++c)
        detail::append_row(body, {r.times[i], r.floor_y[i] + bsr::cell_centre(s.params, static_cast<long long>(c)),
                                  r.rho[i * nc + c], r.u[i * nc + c]});
      body += '\n';
    }
    Provenance p = base;
    p.note("fields.dat: one block per output time; y lab (cm), rho (spheres/cm), u lab (cm/s)");
    set.write_table("fields.dat", p, {"t", "y", "rho", "u"}, body);
  }
}
std::string bsr_summary(const BsrCaseSetup& s, const bsr::RunResult& r) {
  std::string t = "bsr: " + std::string(to_string(r.status)) + ": " + r.message + "\n";
  if (s.scheme == BsrScheme::lagrangian) {
    const auto& l = s.lparams;
    t += "  lagrangian scheme, " + bsr::lagrangian::to_string(l.closure) + " closure, " + std::to_string(r.cells) + " cells (" +
         std::to_string(l.cells_per_sphere) + " per sphere), m0 = " + format_double(l.m0) + " (" +
         (s.m0_given ? "given" : "derived") + "), c = " + format_double(l.sound_speed()) + " cm/s, steps " +
         std::to_string(r.steps) + ", wall " + format_double(r.wall_seconds) + " s\n";
    if (s.lrelax.status != Status::not_run)
      t += "  relaxed start: " + std::string(to_string(s.lrelax.status)) + " (centres moved " + format_double(s.lrelax.change) +
           " d over the last 0.05 s)\n";
    return t;
  }
  t += "  cells " + std::to_string(r.cells) + ", h = " + format_double(s.params.cell()) + " cm, m0 = " +
       format_double(s.params.m0) + ", steps " + std::to_string(r.steps) + "\n";
  t += "  wall " + format_double(r.wall_seconds) + " s, cell-steps/s " + format_double(r.cell_steps_per_second()) +
       ", min density " + format_double(r.min_density) + " /cm\n";
  if (!r.mass.empty())
    t += "  mass " + format_double(r.mass.front()) + " -> " + format_double(r.mass.back()) + "\n";
  if (s.relaxation.status != Status::not_run)
    t += "  relaxed start: " + std::string(to_string(s.relaxation.status)) + " (profile change " +
         format_double(s.relaxation.profile_change) + " of max rho over the last " + format_double(s.relaxation.profile_interval) + " s of " +
         format_double(s.relaxation.time) + " s)\n";
  return t;
}


RunReport run_bsr(const BsrOptions& o) {
  const dem::DemCase c = load_case(o.source);
  const BsrCaseSetup setup = build_bsr_case(c, o.options);
  detail::create_output_directory(o.dir);
  check_writable((std::filesystem::path(o.dir) / "markers.dat").string(), "output directory");
  const bsr::RunResult r = run_bsr_case(setup);
  RunReport report;
  report.text = bsr_summary(setup, r);
  Provenance p{"bsr", o.command_line, {}, {}};
  describe_bsr(c, setup, r, p);
  detail::write_set(
      report, o.dir, bsr_files(), [&](OutputSet& set) { write_bsr_outputs(setup, r, p, set); }, false,
      [] { return std::vector<std::string>{}; });
  report.status = r.status;
  if (r.status != Status::ok) report.message = "error: " + r.message;
  return report;
}

}  // namespace tapdyn::app
