// SPDX-License-Identifier: MIT
// The BSR scheme: kernel, right-hand side, boundaries, initial state and one step (advance).
#include "tapdyn/bsr/bsr.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "checks.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr {
using detail::bad;

namespace {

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

double cell_centre(const BsrParams& p, long long i) { return (static_cast<double>(i) + 0.5) * p.cell(); }

double initial_density(double xi, long long n_spheres, double diameter) {
  const double top = static_cast<double>(n_spheres) * diameter;
  return (xi >= 0.0 && xi < top) ? (2.0 / diameter) * (1.0 - xi / top) : 0.0;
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

}  // namespace tapdyn::bsr
