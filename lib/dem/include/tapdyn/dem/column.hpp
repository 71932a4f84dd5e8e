// SPDX-License-Identifier: MIT
#pragma once
/// A one-dimensional column of spheres on a moving floor (paper Sec. 4.1), integrated with the
/// Verlet–Störmer leapfrog, eqs. (2)–(3). Units: cm, g, s (forces in dyn, energies in erg).
#include <string>
#include <vector>

#include "tapdyn/core/floor.hpp"

namespace tapdyn::dem {

/// Physical parameters of the column. Sphere k = 0 is the lowest; centres stay on one vertical line.
struct ColumnParams {
  std::vector<double> diameters;  ///< d_k (cm), one per sphere, bottom first; each > 0
  std::vector<double> densities;  ///< ρ_k (g/cm³), one per sphere; each > 0 (glass: 2.5)
  double k1 = 1e8;                ///< loading stiffness K1 (dyn/cm); see docs/dem.md for the choice
  double k2 = 1e8 / 0.81;         ///< unloading stiffness K2 (dyn/cm), > K1; e = √(K1/K2) (default e = 0.9)
  double gravity = 981.0;         ///< g (cm/s²), pointing down (−y)
  Floor floor;                    ///< floor kinematics y0(t)

  long long n_spheres() const { return static_cast<long long>(diameters.size()); }
  double restitution() const;     ///< e = √(K1/K2)
  double mass(long long k) const; ///< m_k = ρ_k π d_k³ / 6 (g)
};
/// Throws InvalidArgument naming the field and the constraint (d, ρ, K1 > 0; K2 > K1; g >= 0; the floor's).
void validate(const ColumnParams& p);
/// N identical spheres.
ColumnParams identical_spheres(long long n, double diameter, double density, double k1, double restitution,
                               double gravity, const Floor& floor);

/// Leapfrog state: positions y^i at t_i = i Δt and velocities v^(i−1/2) (staggered, eq. (2)).
/// Contact c = 0 is floor–sphere 0; contact c = k >= 1 joins spheres k − 1 and k.
struct ColumnState {
  long long step = 0;               ///< i
  double dt = 0.0;                  ///< Δt (s), fixed for the life of the state
  std::vector<double> y;            ///< y_k^i (cm), centre heights above the floor's rest level
  std::vector<double> v;            ///< v_k^(i−1/2) (cm/s)
  std::vector<double> delta_max;    ///< Walton–Braun memory δmax per contact (cm)
  // Energy bookkeeping (trapezoidal work, consistent with the leapfrog; see docs/dem.md).
  std::vector<double> delta_prev;   ///< δ_c at step i − 1 (cm)
  std::vector<double> force_prev;   ///< F_c at step i − 1 (dyn)
  double floor_prev = 0.0;          ///< y0(t_(i−1)) (cm)
  double contact_work = 0.0;        ///< Σ_c Σ_j ½(F_c^j + F_c^(j+1))(δ_c^(j+1) − δ_c^j) up to step i − 1 (erg)
  double floor_work = 0.0;          ///< Σ_j ½(F_0^j + F_0^(j+1))(y0^(j+1) − y0^j) up to step i − 1 (erg)
  double initial_energy = 0.0;      ///< E0 = KE + PE + K1 Σ δ_c²/2 at step 0 (erg)
  // Overlap guard.
  double overlap_limit = 0.0;       ///< stop when any δ_c exceeds this (cm); 0: no guard
  double worst_overlap = 0.0;       ///< max δ_c seen so far (cm)
  long long worst_contact = -1;     ///< contact where worst_overlap was seen
  bool overlap_exceeded = false;    ///< set by advance when a δ_c > overlap_limit
  long long violation_contact = -1; ///< the first contact beyond the limit
  double violation_overlap = 0.0;   ///< its overlap (cm)
  double violation_time = 0.0;      ///< and the time (s)
  // Sums from the last advance (cheap section data).
  double mass_y = 0.0;              ///< Σ m_k y_k^(i) (g cm)
  double mass_v = 0.0;              ///< Σ m_k v_k^(i−1/2) (g cm/s)

  double time() const { return static_cast<double>(step) * dt; }
};

/// Workspace of per-sphere constants, computed once (no allocation in the step loop).
struct ColumnConstants {
  std::vector<double> radius, mass, inv_mass;
  double total_mass = 0.0, k1 = 0.0, k2 = 0.0, one_minus_ratio = 0.0, gravity = 0.0;
  Floor floor;
};
ColumnConstants constants(const ColumnParams& p);

/// A column at rest on the fixed floor on the loading branch: the contact under sphere k carries
/// the weight above it, δ_c = g Σ_(j>=c) m_j / K1 (δ_k = k m g / K1 for identical spheres, counting
/// k spheres above the contact). With `gap` > 0 the spheres are instead stacked with gaps of `gap`
/// cm (the lowest `gap` above the floor), at rest. Throws InvalidArgument if gap < 0.
std::vector<double> resting_positions(const ColumnParams& p, double gap = 0.0);

/// Initial leapfrog state at t = 0 from synchronous positions and velocities: v^(−1/2) = v(0) − a(0) Δt/2,
/// δmax = max(δ, 0), and E0. Throws InvalidArgument if sizes differ, dt <= 0, the centres are not
/// ordered, or an initial overlap exceeds `overlap_limit` (cm; overlapping initial positions).
ColumnState initial_state(const ColumnParams& p, const std::vector<double>& y, const std::vector<double>& v, double dt,
                          double overlap_limit);

/// One leapfrog step, eqs. (2)–(3): forces F^i at (y^i, y0(t_i)); v^(i+1/2) = v^(i−1/2) + (F^i/m − g) Δt;
/// y^(i+1) = y^i + v^(i+1/2) Δt. Neighbour contacts only (1-D order is preserved while overlaps stay
/// below the guard), O(N), no allocation. Sets `overlap_exceeded` instead of throwing.
void advance(ColumnState& s, const ColumnConstants& c);

/// Synchronous observables at t_i (computed without changing the state).
struct Sample {
  double t = 0.0;            ///< t_i (s)
  double floor_y = 0.0;      ///< y0(t_i) (cm)
  double floor_v = 0.0;      ///< dy0/dt (cm/s)
  double com_y = 0.0;        ///< centre of mass Σ m y / M (cm)
  double com_v = 0.0;        ///< Σ m v^i / M, v^i = (v^(i−1/2) + v^(i+1/2))/2 (cm/s)
  double ke = 0.0;           ///< Σ m (v^i)²/2 (erg)
  double ke_leapfrog = 0.0;  ///< Σ m v^(i−1/2) v^(i+1/2)/2 (erg), the kinetic energy of the exact audit
  double pe = 0.0;           ///< Σ m g y (erg)
  double elastic = 0.0;      ///< Σ_c recoverable Walton–Braun energy (erg)
  double dissipated = 0.0;   ///< contact work − elastic (erg)
  double floor_work = 0.0;   ///< work done by the floor (erg)
  double residual = 0.0;     ///< ke_leapfrog + pe + elastic + dissipated − E0 − floor_work (erg); round-off
  double residual_sync = 0.0;///< the same with ke in place of ke_leapfrog: O(Δt²) (erg)
};
/// Observables at the state's current step; `v_sync` (size N, preallocated) receives v^i.
Sample sample(const ColumnState& s, const ColumnConstants& c, std::vector<double>& v_sync);

/// Name of a contact for messages: "floor-sphere 1" or "spheres 3-4" (spheres counted from 1).
std::string contact_name(long long c);

}  // namespace tapdyn::dem
