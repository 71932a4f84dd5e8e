// SPDX-License-Identifier: MIT
#include "tapdyn/bsr/output.hpp"

#include <cmath>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr {

CaseSetup build(const dem::DemCase& c, const CaseOptions& o) {
  const dem::DemSetup d = dem::build(c);  // the DEM's validation of every key
  if (c.initial_gap != 0.0)
    throw InvalidArgument("initial_gap = " + format_double(c.initial_gap) +
                          "; the BSR model starts from a packed column at rest: must be 0");
  CaseSetup s;
  s.n_spheres = c.n_spheres;
  BsrParams& p = s.params;
  p.diameter = c.diameter;
  p.density = c.density;
  p.k1 = c.k1;
  p.restitution = c.restitution;
  p.gravity = c.gravity;
  p.floor = d.params.floor;
  p.cells_per_radius = o.cells_per_radius;
  p.dissipation_velocity = o.dissipation_velocity;
  if (!(o.height >= 0.0 && std::isfinite(o.height)))
    throw InvalidArgument("height = " + format_double(o.height) + "; must be a finite value >= 0 (0: N d + 2 cm)");
  p.height = o.height > 0.0 ? o.height : static_cast<double>(c.n_spheres) * c.diameter + 2.0;
  p.m0 = o.m0 > 0.0 ? o.m0 : hydrostatic_m0(p, c.n_spheres);
  if (o.m0 < 0.0) throw InvalidArgument("m0 = " + format_double(o.m0) + "; must be >= 0 (0: hydrostatic)");
  s.options.duration = c.duration;
  s.options.output_interval = c.output_interval;
  s.options.courant = o.courant;
  validate(s.options);
  s.initial = initial_state(p, c.n_spheres);
  if (o.relax) {
    s.relaxation = relax_column(p, s.initial, RelaxOptions{});
    if (s.relaxation.status == Status::non_finite)
      throw InvalidArgument("m0 = " + format_double(p.m0) + ": the static column does not relax (non-finite at t = " +
                            format_double(s.relaxation.time) + " s); choose another m0");
    s.initial = s.relaxation.state;
  }
  return s;
}

void describe(const dem::DemCase& c, const CaseSetup& s, const RunResult& r, Provenance& p) {
  dem::DemCase copy = c;
  dem::visit_fields(copy, [&p](std::string_view name, auto& ref, const char*) {
    using T = std::decay_t<decltype(ref)>;
    if constexpr (std::is_same_v<T, std::string>) p.add(std::string(name), ref);
    else if constexpr (std::is_same_v<T, bool>) p.add(std::string(name), std::string(ref ? "true" : "false"));
    else p.add(std::string(name), ref);
  });
  p.add("bsr.m0", s.params.m0);
  p.add("bsr.cells_per_radius", s.params.cells_per_radius);
  p.add("bsr.cell", s.params.cell());
  p.add("bsr.height", s.params.height);
  p.add("bsr.courant", s.options.courant);
  p.add("bsr.dissipation_velocity", s.params.dissipation_velocity);
  p.add("bsr.hyperviscosity", s.params.hyperviscosity);
  p.add("bsr.edge_fraction", s.params.edge_fraction);
  p.add("bsr.vacuum_fraction", s.params.vacuum_fraction);
  p.add("bsr.relax", std::string(s.relaxation.status == Status::not_run ? "false" : "true"));
  if (s.relaxation.status != Status::not_run) {
    p.add("bsr.relax_status", std::string(to_string(s.relaxation.status)));
    p.add("bsr.relax_time", s.relaxation.time);
    p.add("bsr.relax_residual_velocity", s.relaxation.residual_velocity);
    p.add("bsr.relax_profile_change", s.relaxation.profile_change);
    p.add("bsr.relax_profile_interval", s.relaxation.profile_interval);
  }
  p.add("status", std::string(to_string(r.status)));
  p.add("message", r.message);
  p.add("steps", r.steps);
  p.note("BSR model: D. Blackmore et al., eq. (8), in the floor frame; derivation in docs/bsr.md");
  p.note("SSP-RK3: C.-W. Shu and S. Osher, J. Comput. Phys. 77, 439 (1988)");
}

std::vector<std::string> write_outputs(const CaseSetup& s, const RunResult& r, const Provenance& base,
                                       const std::string& dir) {
  std::vector<std::string> out;
  const std::size_t nt = r.times.size(), nk = static_cast<std::size_t>(s.n_spheres);
  {
    std::vector<std::string> cols{"t", "floor_y"};
    for (std::size_t k = 1; k <= nk; ++k) cols.push_back("y_" + std::to_string(k));
    std::string body;
    for (std::size_t i = 0; i < nt; ++i) {
      append_double(body, r.times[i]);
      body += ' ';
      append_double(body, r.floor_y[i]);
      for (std::size_t k = 0; k < nk; ++k) {
        body += ' ';
        append_double(body, r.markers[i * nk + k]);
      }
      body += '\n';
    }
    Provenance p = base;
    p.note("markers.dat: Lagrangian markers dy/dt = u started at the sphere centres, lab frame (cm)");
    write_table(dir + "/markers.dat", p, cols, body);
    out.push_back(dir + "/markers.dat");
  }
  {
    std::string body;
    for (std::size_t i = 0; i < nt; ++i) {
      append_double(body, r.times[i]);
      body += ' ';
      append_double(body, r.ke[i]);
      body += ' ';
      append_double(body, r.mass[i]);
      body += '\n';
    }
    Provenance p = base;
    p.note("energy.dat: lab kinetic energy (erg) and mass sum rho h (spheres)");
    write_table(dir + "/energy.dat", p, {"t", "ke", "mass"}, body);
    out.push_back(dir + "/energy.dat");
  }
  if (!r.rho.empty()) {
    const auto nc = static_cast<std::size_t>(r.cells);
    std::string body;
    for (std::size_t i = 0; i < nt && (i + 1) * nc <= r.rho.size(); ++i) {
      for (std::size_t c = 0; c < nc; ++c) {
        append_double(body, r.times[i]);
        body += ' ';
        append_double(body, r.floor_y[i] + cell_centre(s.params, static_cast<long long>(c)));
        body += ' ';
        append_double(body, r.rho[i * nc + c]);
        body += ' ';
        append_double(body, r.u[i * nc + c]);
        body += '\n';
      }
      body += '\n';
    }
    Provenance p = base;
    p.note("fields.dat: one block per output time; y lab (cm), rho (spheres/cm), u lab (cm/s)");
    write_table(dir + "/fields.dat", p, {"t", "y", "rho", "u"}, body);
    out.push_back(dir + "/fields.dat");
  }
  return out;
}

std::string summary(const CaseSetup& s, const RunResult& r) {
  std::string t = "bsr: " + std::string(to_string(r.status)) + ": " + r.message + "\n";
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

}  // namespace tapdyn::bsr
