// SPDX-License-Identifier: MIT
#include "tapdyn/bsr/bsr.hpp"
#include "tapdyn/core/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& rule) {
  throw InvalidArgument(field + " = " + format_double(value) + "; " + rule);
}

long long kernel_half_width(const BsrParams& p) { return 2 * p.cells_per_radius; }  // J: 2r = J h
long long ghosts(const BsrParams& p) { return std::max<long long>(kernel_half_width(p), 2); }

/// Weight of a pair with separating speed w (w < 0 approaching): D̄ − ((1 − e²)/2) σ_v(w), D̄ = (1 + e²)/2,
/// so 1 approaching and e² separating; σ_v = tanh(w/v) for v > 0, the sign function of eq. (8) for v = 0.
double dissipation(double w, double e2, double v) {
  const double s = v > 0.0 ? std::tanh(w / v) : (w > 0.0 ? 1.0 : (w < 0.0 ? -1.0 : 0.0));
  return 0.5 * (1.0 + e2) - 0.5 * (1.0 - e2) * s;
}

/// −ÿ0(t), the pseudo-force of the floor frame between velocity jumps. A half-sine tap or a
/// vibration obeys ÿ0 = −ω² y0 with ω = π/τ or 2πf, and y0 = 0 between taps.
double pseudo_force(const Floor& f, double t) {
  switch (f.motion) {
    case FloorMotion::fixed: return 0.0;
    case FloorMotion::single_tap:
    case FloorMotion::periodic: {
      const double w = std::numbers::pi / f.duration;
      return w * w * floor_position(f, t);
    }
    case FloorMotion::vibration: {
      const double w = 2.0 * std::numbers::pi * f.frequency;
      return w * w * floor_position(f, t);
    }
  }
  return 0.0;
}

/// Padded copies of the fields with the boundary ghosts filled (index i + G is cell i).
struct Work {
  std::vector<double> rho, u, f, drho, du, dm;
  std::vector<double> rho0, u0, m0, rho1, u1, m1;
  std::vector<long long> near;
};
thread_local Work work;

void fill_ghosts(std::vector<double>& rho, std::vector<double>& u, long long n, long long g, TopBoundary top) {
  const auto G = static_cast<std::size_t>(g);
  const auto N = static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < G; ++k) {  // floor: the mirror image column
    rho[G - 1 - k] = rho[G + k];
    u[G - 1 - k] = -u[G + k];
  }
  for (std::size_t k = 0; k < G; ++k) {
    const std::size_t i = G + N + k;
    if (top == TopBoundary::mirror) {
      rho[i] = rho[G + N - 1 - k];
      u[i] = -u[G + N - 1 - k];
    } else {
      rho[i] = 0.0;
      u[i] = 3.0 * u[i - 1] - 3.0 * u[i - 2] + u[i - 3];
    }
  }
}

/// Vacuum extension: a cell with ρ < rho_vac carries no mass, so its velocity is replaced by that of
/// the nearest cell with mass (ties: the lower one). Otherwise the free-falling "test particle"
/// velocity of the vacuum would be mixed into the column's edge by the edge flux (docs/bsr.md).
void extend_vacuum(std::vector<double>& u, const std::vector<double>& rho, std::size_t first, std::size_t count,
                   double rho_vac, std::vector<long long>& near) {
  near.assign(count, -1);
  long long last = -1;
  for (std::size_t i = 0; i < count; ++i) {
    if (rho[first + i] >= rho_vac) last = static_cast<long long>(i);
    near[i] = last;
  }
  last = -1;
  for (std::size_t ii = count; ii-- > 0;) {
    if (rho[first + ii] >= rho_vac) last = static_cast<long long>(ii);
    if (rho[first + ii] >= rho_vac || last < 0) continue;
    const long long i = static_cast<long long>(ii);
    if (near[ii] < 0 || last - i < i - near[ii]) near[ii] = last;
  }
  for (std::size_t i = 0; i < count; ++i)
    if (rho[first + i] < rho_vac && near[i] >= 0) u[first + i] = u[first + static_cast<std::size_t>(near[i])];
}

double interpolate_u(const std::vector<double>& u, double xi, double h, long long g, long long n) {
  // Linear between cell centres; ξ_i = (i + ½)h, padded index i + g.
  double s = xi / h - 0.5;
  const double lo = -static_cast<double>(g), hi = static_cast<double>(n + g - 2);
  s = std::clamp(s, lo, hi);
  const double fl = std::floor(s);
  const auto j = static_cast<std::size_t>(static_cast<long long>(fl) + g);
  const double a = s - fl;
  return (1.0 - a) * u[j] + a * u[j + 1];
}

/// Right-hand side of the semi-discrete system at time t; fields in work.rho/work.u (padded, ghosts
/// filled here). `c_hv` (signal speed) and `rho_edge` (edge threshold) are frozen for the step.
/// Face form: dρ_k = −(Φ_{k+½} − Φ_{k−½})/h, du_k = −(Ψ_{k+½} − Ψ_{k−½})/h + a_k + ext, with
/// central fluxes Φ = ½(F_k + F_{k+1}) + κc G[ρ], Ψ = ¼(u_k² + u_{k+1}²) + κc G[u] (G the third
/// difference, so that the damping is −κ c/h Δ⁴), except at faces next to a cell with ρ < rho_edge
/// (the free top, gaps), where the local Lax–Friedrichs (Rusanov) flux ½(F_k + F_{k+1}) − ½c(ρ_{k+1} − ρ_k)
/// keeps ρ >= 0 (docs/bsr.md).
void rhs(const BsrParams& p, const std::vector<double>& markers, double t, double c_hv, double rho_edge,
         double rho_vac) {
  const long long n = p.n_cells(), g = ghosts(p), J = kernel_half_width(p);
  const double h = p.cell(), d = p.diameter;
  if (rho_vac > 0.0)
    extend_vacuum(work.u, work.rho, static_cast<std::size_t>(g), static_cast<std::size_t>(n), rho_vac, work.near);
  fill_ghosts(work.rho, work.u, n, g, p.top);
  auto& rho = work.rho;
  auto& u = work.u;
  const std::size_t np = rho.size();
  for (std::size_t i = 0; i < np; ++i) work.f[i] = rho[i] * u[i];
  const double e2 = p.restitution * p.restitution;
  const double pre = p.interaction ? p.kernel_prefactor() * h : 0.0;
  const double vd = p.dissipation_velocity;
  const double ext = -p.gravity + pseudo_force(p.floor, t);
  const double kc = p.hyperviscosity * c_hv;
  const double c2_per_rho = p.interaction ? p.kernel_prefactor() * d * d * d / 3.0 : 0.0;  // D <= 1: an upper bound
  // Face fluxes for faces k−½, k = G .. G + N (face k−½ lies between padded cells k − 1 and k).
  auto& phi = work.rho0;
  auto& psi = work.u0;
  phi.assign(np, 0.0);
  psi.assign(np, 0.0);
  const auto G = static_cast<std::size_t>(g), N = static_cast<std::size_t>(n);
  for (std::size_t k = G; k <= G + N; ++k) {
    const std::size_t a = k - 1, b = k;
    const double fr = 0.5 * (work.f[a] + work.f[b]), fu = 0.25 * (u[a] * u[a] + u[b] * u[b]);
    if (std::min(rho[a], rho[b]) < rho_edge) {
      // Local Lax–Friedrichs with the signal speed of the kernel's reach: |u| + c(ρ̂), c² = K1 d³ ρ̂/(3 m m0)
      // (D <= 1), ρ̂ the largest density within 2r of the face (the force on a thin edge layer comes from
      // the mass within 2r, so a purely local c(ρ) would underestimate its speed; docs/bsr.md).
      double rho_hat = 0.0;
      for (std::size_t q = a - static_cast<std::size_t>(J) + 1; q <= b + static_cast<std::size_t>(J) - 1; ++q)
        rho_hat = std::max(rho_hat, rho[q]);
      const double cl = std::max(std::abs(u[a]), std::abs(u[b])) + std::sqrt(c2_per_rho * rho_hat);
      phi[k] = fr - 0.5 * cl * (rho[b] - rho[a]);
      psi[k] = fu - 0.5 * cl * (u[b] - u[a]);
    } else {
      phi[k] = fr + kc * (rho[b + 1] - 3.0 * rho[b] + 3.0 * rho[a] - rho[a - 1]);
      psi[k] = fu + kc * (u[b + 1] - 3.0 * u[b] + 3.0 * u[a] - u[a - 1]);
    }
  }
  for (long long i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i + g);
    double a = 0.0;
    if (pre != 0.0) {
      // Trapezoid over z = jh, |j| < J (the end points have weight (2r − |z|) = 0, j = 0 has σ = 0).
      const bool elastic = e2 == 1.0;  // D ≡ 1: skip the tanh
      for (long long j = 1; j < J; ++j) {
        const double w = d - static_cast<double>(j) * h;
        const auto up = k + static_cast<std::size_t>(j), dn = k - static_cast<std::size_t>(j);
        const double d_up = elastic ? 1.0 : dissipation(u[up] - u[k], e2, vd);
        const double d_dn = elastic ? 1.0 : dissipation(u[k] - u[dn], e2, vd);
        a -= w * rho[up] * d_up;  // mass above pushes down
        a += w * rho[dn] * d_dn;  // mass below pushes up
      }
      a *= pre;
    }
    const double xi = (static_cast<double>(i) + 0.5) * h;
    double dr = -(phi[k + 1] - phi[k]) / h;
    double du = -(psi[k + 1] - psi[k]) / h + a + ext - p.drag * u[k];
    if (p.source_rho) dr += p.source_rho(xi, t);
    if (p.source_u) du += p.source_u(xi, t);
    work.drho[k] = dr;
    work.du[k] = du;
  }
  for (std::size_t m = 0; m < markers.size(); ++m) work.dm[m] = interpolate_u(u, markers[m], h, g, n);
}

}  // namespace

double pair_weight(double w, double restitution, double dissipation_velocity) {
  return dissipation(w, restitution * restitution, dissipation_velocity);
}

long long BsrParams::n_cells() const { return static_cast<long long>(std::ceil(height / cell() - 1e-9)); }
double BsrParams::mass() const { return density * std::numbers::pi * diameter * diameter * diameter / 6.0; }
double BsrParams::kernel_prefactor() const { return k1 / (mass() * m0); }

void validate(const BsrParams& p) {
  if (!(p.diameter > 0.0)) bad("BsrParams::diameter", p.diameter, "must be > 0");
  if (!(p.density > 0.0)) bad("BsrParams::density", p.density, "must be > 0");
  if (!(p.k1 > 0.0)) bad("BsrParams::k1", p.k1, "must be > 0");
  if (!(p.restitution > 0.0 && p.restitution <= 1.0)) bad("BsrParams::restitution", p.restitution, "must be in (0, 1]");
  if (!(p.gravity >= 0.0)) bad("BsrParams::gravity", p.gravity, "must be >= 0");
  if (!(p.m0 > 0.0 && std::isfinite(p.m0))) bad("BsrParams::m0", p.m0, "must be > 0");
  if (!(p.height > 0.0)) bad("BsrParams::height", p.height, "must be > 0");
  if (p.cells_per_radius < 1 || p.cells_per_radius > 1000)
    bad("BsrParams::cells_per_radius", static_cast<double>(p.cells_per_radius), "must be in [1, 1000]");
  if (!(p.vacuum_fraction >= 0.0 && p.vacuum_fraction <= p.edge_fraction))
    bad("BsrParams::vacuum_fraction", p.vacuum_fraction, "must be in [0, edge_fraction]");
  if (!(p.drag >= 0.0 && std::isfinite(p.drag))) bad("BsrParams::drag", p.drag, "must be >= 0");
  if (!(p.dissipation_velocity >= 0.0)) bad("BsrParams::dissipation_velocity", p.dissipation_velocity, "must be >= 0");
  if (!(p.edge_fraction >= 0.0 && p.edge_fraction < 1.0)) bad("BsrParams::edge_fraction", p.edge_fraction, "must be in [0, 1)");
  if (!(p.hyperviscosity >= 0.0 && p.hyperviscosity <= 0.1))
    bad("BsrParams::hyperviscosity", p.hyperviscosity, "must be in [0, 0.1]");
  if (p.n_cells() < 3 * ghosts(p)) bad("BsrParams::height", p.height, "must span at least 6 sphere radii");
  tapdyn::validate(p.floor);
}

void validate(const RunOptions& o) {
  if (!(o.duration >= 0.0 && std::isfinite(o.duration))) bad("RunOptions::duration", o.duration, "must be >= 0");
  if (!(o.output_interval > 0.0)) bad("RunOptions::output_interval", o.output_interval, "must be > 0");
  if (!(o.courant > 0.0 && o.courant <= max_courant))
    bad("RunOptions::courant", o.courant, "must be in (0, " + format_double(max_courant) + "]");
  if (!(o.negative_density_tolerance >= 0.0))
    bad("RunOptions::negative_density_tolerance", o.negative_density_tolerance, "must be >= 0");
  if (o.max_steps < 1) bad("RunOptions::max_steps", static_cast<double>(o.max_steps), "must be >= 1");
}

double cell_centre(const BsrParams& p, long long i) { return (static_cast<double>(i) + 0.5) * p.cell(); }

double initial_density(double xi, long long n_spheres, double diameter) {
  const double top = static_cast<double>(n_spheres) * diameter;
  return (xi >= 0.0 && xi < top) ? (2.0 / diameter) * (1.0 - xi / top) : 0.0;
}

double hydrostatic_m0(const BsrParams& p, long long n_spheres) {
  if (!(p.gravity > 0.0)) bad("BsrParams::gravity", p.gravity, "must be > 0 for a hydrostatic column");
  if (n_spheres < 1) bad("n_spheres", static_cast<double>(n_spheres), "must be >= 1");
  const double dbar = 0.5 * (1.0 + p.restitution * p.restitution);
  return 2.0 * p.k1 * dbar * p.diameter / (3.0 * p.mass() * p.gravity * static_cast<double>(n_spheres));
}

BsrState initial_state(const BsrParams& p, long long n_spheres) {
  validate(p);
  if (n_spheres < 1) bad("n_spheres", static_cast<double>(n_spheres), "must be >= 1");
  const double top = static_cast<double>(n_spheres) * p.diameter;
  if (top + p.diameter > p.height)
    bad("BsrParams::height", p.height, "must be >= (N + 1) d = " + format_double(top + p.diameter));
  BsrState s;
  const long long n = p.n_cells();
  s.rho.resize(static_cast<std::size_t>(n));
  s.u.assign(static_cast<std::size_t>(n), -floor_velocity(p.floor, 0.0));
  for (long long i = 0; i < n; ++i)
    s.rho[static_cast<std::size_t>(i)] = initial_density(cell_centre(p, i), n_spheres, p.diameter);
  for (long long k = 0; k < n_spheres; ++k) s.markers.push_back((static_cast<double>(k) + 0.5) * p.diameter);
  return s;
}

double signal_speed(const BsrState& s, const BsrParams& p) {
  double umax = 0.0, rmax = 0.0;
  for (std::size_t i = 0; i < s.u.size(); ++i) {
    umax = std::max(umax, std::abs(s.u[i]));
    rmax = std::max(rmax, s.rho[i]);
  }
  const double c = p.interaction ? std::sqrt(p.kernel_prefactor() * rmax * p.diameter * p.diameter * p.diameter / 3.0) : 0.0;
  return umax + c;
}

double max_time_step(const BsrState& s, const BsrParams& p, double courant) {
  const double v = signal_speed(s, p);
  return v > 0.0 ? courant * p.cell() / v : courant * std::sqrt(p.cell() / std::max(p.gravity, 1e-300));
}

void advance(BsrState& s, const BsrParams& p, double dt) {
  if (!(dt > 0.0)) bad("advance: dt", dt, "must be > 0");
  const double c_hv = signal_speed(s, p);
  double rho_max = 0.0;
  for (double v : s.rho) rho_max = std::max(rho_max, v);
  const double rho_edge = p.edge_fraction * rho_max;
  const double rho_vac = p.vacuum_fraction * rho_max;
  const double limit = max_time_step(s, p, max_courant);
  if (dt > limit)
    bad("advance: dt", dt, "exceeds the Courant limit " + format_double(max_courant) + " (dt <= " + format_double(limit) + " s)");
  const long long n = p.n_cells(), g = ghosts(p);
  const auto G = static_cast<std::size_t>(g), N = static_cast<std::size_t>(n);
  const std::size_t np = N + 2 * G, nm = s.markers.size();
  for (auto* v : {&work.rho, &work.u, &work.f, &work.drho, &work.du}) v->assign(np, 0.0);
  work.dm.assign(nm, 0.0);
  std::vector<double> m = s.markers;
  // Shu–Osher SSP-RK3: y1 = y + dt L(y, t); y2 = ¾y + ¼(y1 + dt L(y1, t + dt));
  // y' = ⅓y + ⅔(y2 + dt L(y2, t + dt/2)).
  const double stage_t[3] = {s.t, s.t + dt, s.t + 0.5 * dt};
  const double a_old[3] = {0.0, 0.75, 1.0 / 3.0};
  for (std::size_t i = 0; i < N; ++i) {
    work.rho[G + i] = s.rho[i];
    work.u[G + i] = s.u[i];
  }
  for (int st = 0; st < 3; ++st) {
    rhs(p, m, stage_t[st], c_hv, rho_edge, rho_vac);
    const double a = a_old[st], b = 1.0 - a;
    for (std::size_t i = 0; i < N; ++i) {
      const std::size_t k = G + i;
      work.rho[k] = a * s.rho[i] + b * (work.rho[k] + dt * work.drho[k]);
      work.u[k] = a * s.u[i] + b * (work.u[k] + dt * work.du[k]);
    }
    for (std::size_t q = 0; q < nm; ++q) m[q] = a * s.markers[q] + b * (m[q] + dt * work.dm[q]);
  }
  if (rho_vac > 0.0) extend_vacuum(work.u, work.rho, G, N, rho_vac, work.near);
  for (std::size_t i = 0; i < N; ++i) {
    s.rho[i] = work.rho[G + i];
    s.u[i] = work.u[G + i];
  }
  s.markers = std::move(m);
  s.t += dt;
}

double total_mass(const BsrState& s, const BsrParams& p) {
  double m = 0.0;
  for (double r : s.rho) m += r;
  return m * p.cell();
}

double mass_coordinate(const BsrState& s, const BsrParams& p, double xi) {
  const double h = p.cell();
  double m = 0.0;
  for (std::size_t i = 0; i < s.rho.size(); ++i) {
    const double lo = static_cast<double>(i) * h;
    if (xi <= lo) break;
    m += s.rho[i] * std::min(h, xi - lo);
  }
  return m;
}

RelaxResult relax_column(const BsrParams& p0, const BsrState& start, const RelaxOptions& o) {
  BsrParams p = p0;
  p.floor = Floor{};  // fixed floor
  p.source_u = nullptr;
  p.source_rho = nullptr;
  validate(p);
  if (!(o.duration > 0.0 && std::isfinite(o.duration))) bad("RelaxOptions::duration", o.duration, "must be > 0");
  if (!(o.drag >= 0.0 && std::isfinite(o.drag))) bad("RelaxOptions::drag", o.drag, "must be >= 0");
  if (!(o.courant > 0.0 && o.courant <= max_courant)) bad("RelaxOptions::courant", o.courant, "must be in (0, 1]");
  if (!(o.check_interval > 0.0 && std::isfinite(o.check_interval)))
    bad("RelaxOptions::check_interval", o.check_interval, "must be > 0");
  if (!(o.tolerance >= 0.0)) bad("RelaxOptions::tolerance", o.tolerance, "must be >= 0");
  if (static_cast<long long>(start.rho.size()) != p.n_cells())
    throw InvalidArgument("relax_column: state has " + std::to_string(start.rho.size()) + " cells; params need " +
                          std::to_string(p.n_cells()));
  if (o.drag > 0.0) {
    p.drag = o.drag;
  } else {
    // c(0)² = g H for the hydrostatic column; fundamental ω1 ≈ π c/(2H), critically damped at γ = 2ω1.
    double top = 0.0;
    for (std::size_t i = 0; i < start.rho.size(); ++i)
      if (start.rho[i] > 0.0) top = cell_centre(p, static_cast<long long>(i));
    const double H = std::max(top, p.diameter);
    p.drag = 2.0 * std::numbers::pi * std::sqrt(p.gravity * H) / (2.0 * H);
  }
  BsrState s = start;
  s.t = 0.0;
  std::fill(s.u.begin(), s.u.end(), 0.0);
  RelaxResult r;
  r.drag = p.drag;
  // The column's velocity: cells with ρ >= edge_fraction × max ρ (the thin edge layer above them
  // carries a negligible mass and a numerical precursor flux; docs/bsr.md).
  auto umax = [&s, &p]() {
    double v = 0.0, rmax = 0.0;
    for (double x : s.rho) rmax = std::max(rmax, x);
    for (std::size_t i = 0; i < s.u.size(); ++i)
      if (s.rho[i] >= p.edge_fraction * rmax) v = std::max(v, std::abs(s.u[i]));
    return v;
  };
  // Profile change over the last check interval: a snapshot on the first step at or after
  // duration − check_interval (the start if the run is shorter), compared with the end state.
  std::vector<double> snapshot = s.rho;
  double snapshot_t = 0.0;
  bool snapped = !(o.duration > o.check_interval);
  Progress progress("bsr time (per mille)", 1000);
  while (s.t < o.duration) {
    advance(s, p, std::min(max_time_step(s, p, o.courant), o.duration - s.t + 1e-300));
    ++r.steps;
    progress.update(std::llround(1000.0 * std::min(1.0, s.t / o.duration)));
    if (!snapped && s.t >= o.duration - o.check_interval) {
      snapshot = s.rho;
      snapshot_t = s.t;
      snapped = true;
    }
    for (std::size_t i = 0; i < s.rho.size(); ++i)
      if (!std::isfinite(s.rho[i]) || !std::isfinite(s.u[i])) {
        r.status = Status::non_finite;
        r.time = s.t;
        r.residual_velocity = umax();
        r.state = s;
        return r;
      }
  }
  {
    double dm = 0.0, rm = 0.0;
    for (std::size_t i = 0; i < s.rho.size(); ++i) {
      dm = std::max(dm, std::abs(s.rho[i] - snapshot[i]));
      rm = std::max(rm, s.rho[i]);
    }
    r.profile_change = rm > 0.0 ? dm / rm : 0.0;
    r.profile_interval = s.t - snapshot_t;
  }
  r.status = r.profile_change <= o.tolerance ? Status::ok : Status::not_converged;
  r.time = s.t;
  r.residual_velocity = umax();
  for (std::size_t i = 0; i < s.rho.size(); ++i) r.kinetic_energy += 0.5 * p.mass() * s.rho[i] * s.u[i] * s.u[i] * p.cell();
  s.t = 0.0;
  s.u.assign(s.u.size(), -floor_velocity(p0.floor, 0.0));
  s.markers = start.markers;
  r.state = std::move(s);
  return r;
}

double RunResult::cell_steps_per_second() const {
  return wall_seconds > 0.0 ? static_cast<double>(cells) * static_cast<double>(steps) / wall_seconds : 0.0;
}

RunResult run(const BsrParams& p, const BsrState& s0, const RunOptions& o) {
  validate(p);
  validate(o);
  const long long n = p.n_cells();
  if (static_cast<long long>(s0.rho.size()) != n || s0.u.size() != s0.rho.size())
    throw InvalidArgument("bsr::run: state has " + std::to_string(s0.rho.size()) + " cells; params need " +
                          std::to_string(n));
  RunResult r;
  r.cells = n;
  BsrState s = s0;
  const double t_end = s0.t + o.duration;
  // Floor velocity jumps (half-sine starts and ends, a vibration's start): u_rel −= Δẏ0 there.
  std::vector<std::pair<double, double>> jumps;
  const Floor& fl = p.floor;
  if (fl.motion == FloorMotion::single_tap || fl.motion == FloorMotion::periodic) {
    const double dv = fl.amplitude * std::numbers::pi / fl.duration;
    for (long long k = 0;; ++k) {
      const double ts = tap_start(fl, k);
      if (ts < 0.0 || ts > t_end) break;
      if (ts > s0.t) jumps.emplace_back(ts, dv);
      if (ts + fl.duration > s0.t && ts + fl.duration <= t_end) jumps.emplace_back(ts + fl.duration, dv);
    }
  } else if (fl.motion == FloorMotion::vibration && fl.start > s0.t && fl.start <= t_end) {
    jumps.emplace_back(fl.start, 2.0 * std::numbers::pi * fl.frequency * fl.amplitude);
  }
  std::sort(jumps.begin(), jumps.end());
  double rho_ref = 0.0;
  for (double v : s0.rho) rho_ref = std::max(rho_ref, v);
  const double neg_limit = -o.negative_density_tolerance * rho_ref;

  auto record = [&]() {
    const double y0 = floor_position(fl, s.t), v0 = floor_velocity(fl, s.t);
    r.times.push_back(s.t);
    r.floor_y.push_back(y0);
    for (double m : s.markers) r.markers.push_back(y0 + m);
    double ke = 0.0;
    for (std::size_t i = 0; i < s.rho.size(); ++i) ke += s.rho[i] * (s.u[i] + v0) * (s.u[i] + v0);
    r.ke.push_back(0.5 * p.mass() * ke * p.cell());
    r.mass.push_back(total_mass(s, p));
    if (o.record_fields) {
      r.rho.insert(r.rho.end(), s.rho.begin(), s.rho.end());
      for (double v : s.u) r.u.push_back(v + v0);
    }
  };
  record();
  const auto start = std::chrono::steady_clock::now();
  std::size_t next_jump = 0;
  long long next_out = 1;
  const double tiny = 1e-12 * std::max(o.output_interval, 1e-300);
  r.status = Status::ok;
  Progress progress("bsr time (per mille)", 1000);
  while (s.t < t_end - tiny) {
    progress.update(std::llround(1000.0 * std::min(1.0, (s.t - s0.t) / (t_end - s0.t))));
    if (r.steps >= o.max_steps) {
      r.status = Status::not_converged;
      r.message = "step limit " + std::to_string(o.max_steps) + " reached at t = " + format_double(s.t) + " s";
      break;
    }
    const double t_out = std::min(s0.t + static_cast<double>(next_out) * o.output_interval, t_end);
    double target = t_out;
    if (next_jump < jumps.size()) target = std::min(target, jumps[next_jump].first);
    double dt = max_time_step(s, p, o.courant);
    bool hit = false;
    if (s.t + dt >= target - tiny) {
      dt = target - s.t;
      hit = true;
    } else if (s.t + 2.0 * dt > target) {
      dt = 0.5 * (target - s.t);  // two near-equal steps rather than one sliver
    }
    advance(s, p, dt);
    ++r.steps;
    if (hit) s.t = target;
    // Non-finite or negative density (beyond the tolerance) stops the run, keeping the records.
    for (std::size_t i = 0; i < s.rho.size(); ++i) {
      r.min_density = std::min(r.min_density, s.rho[i]);
      if (!std::isfinite(s.rho[i]) || !std::isfinite(s.u[i]) || s.rho[i] < neg_limit) {
        r.status = Status::non_finite;
        r.message = std::string(std::isfinite(s.rho[i]) && std::isfinite(s.u[i]) ? "negative density " : "non-finite field ") +
                    "rho = " + format_double(s.rho[i]) + " /cm at t = " + format_double(s.t) + " s, xi = " +
                    format_double(cell_centre(p, static_cast<long long>(i))) + " cm above the floor (cell " +
                    std::to_string(i) + ")";
        break;
      }
    }
    if (r.status != Status::ok) break;
    while (next_jump < jumps.size() && jumps[next_jump].first <= s.t + tiny) {
      for (double& v : s.u) v -= jumps[next_jump].second;
      ++next_jump;
    }
    if (s.t >= t_out - tiny) {
      record();
      ++next_out;
    }
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.status == Status::ok) r.message = "completed " + std::to_string(r.steps) + " steps";
  r.final_state = std::move(s);
  return r;
}

}  // namespace tapdyn::bsr
