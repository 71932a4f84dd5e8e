// SPDX-License-Identifier: MIT
#pragma once
/// The BSR column in mass (Lagrangian) coordinates (issue 15; docs/methods/bsr.md, "Mass coordinates").
///
/// The column of N spheres (mass m each) is cut into N q cells of equal mass m/q in the mass variable
/// M ∈ [0, N] (spheres). Cell i carries the position x_i (lab, cm) of its centre, M_i = (i + ½)/q, and
/// the momentum p_i (g cm/s). The density between two neighbours is exactly ρ = (1/q)/(x_{i+1} − x_i)
/// (spheres/cm) and the free top is the face above the last cell (no force acts through it). Two
/// closures (closures.hpp): the paper's kernel of eq. (8) with the corrections of docs/methods/bsr.md, as a
/// pair force between cells, and the chain's contact law P = K1 (d − 1/ρ)₊ between neighbours. The
/// floor is a mirror (each cell meets the images of the cells, as in the Eulerian solver); the floor
/// moves by dem::floor_position. Time stepping: velocity Verlet (symplectic) for the conservative
/// part (the weight D̄ = (1 + e²)/2), with the dissipative part of the Walton–Braun weights added by
/// Strang splitting as pairwise impulses. Units: cm, g, s.
///
/// The elastic Hamiltonian (e = 1, no drag) is public for other checks (e.g. bi-Hamiltonian tests):
/// `hamiltonian` and `hamiltonian_gradient` below. See also tapdyn::bsr::run (the Eulerian solver).
#include <string>
#include <vector>

#include "tapdyn/core/status.hpp"
#include "tapdyn/core/floor.hpp"

namespace tapdyn::bsr::lagrangian {

/// The pressure law between cells.
enum class Closure {
  kernel,   ///< eq. (8): every pair closer than d pushes with (K1/m0)(1/q)² D (d − |x_j − x_i|)
  contact,  ///< the chain: neighbours push with (K1/m0) D (d − q (x_{i+1} − x_i))₊ = (K1/m0) D (d − 1/ρ)₊
};
std::string to_string(Closure c);
/// Parses "kernel" or "contact"; throws InvalidArgument naming `what`.
Closure parse_closure(const std::string& text, const std::string& what);

/// Physical and numerical parameters.
struct Params {
  long long n_spheres = 10;
  double diameter = 0.2;       ///< d (cm)
  double density = 2.5;        ///< material density (g/cm³); sphere mass m = density·πd³/6
  double k1 = 1e8;             ///< Walton–Braun loading stiffness K1 (dyn/cm)
  double restitution = 0.9;    ///< e in (0, 1]: weight 1 approaching, e² separating (docs/methods/bsr.md)
  double gravity = 981.0;      ///< g (cm/s²)
  double m0 = 1.0;             ///< stiffness divisor: K1/m0 (kernel: hydrostatic_m0 makes the column N d tall)
  double dissipation_velocity = 0.1;  ///< v_D (cm/s): σ(w) smoothed to tanh(w/v_D); 0: sign function
  Closure closure = Closure::contact;
  long long cells_per_sphere = 8;  ///< q: cells per sphere (q = 1 with the contact closure is the DEM chain)
  bool floor = true;           ///< false: no floor (a free column; momentum is conserved)
  Floor floor_motion;     ///< y0(t) of the floor
  double top_wall = 0.0;       ///< > 0: a fixed mirror wall at this lab height (cm), for tests; 0: free top
  double drag = 0.0;           ///< γ (1/s) of a drag −γ p (relaxation only)

  double sphere_mass() const;  ///< m (g)
  double cell_mass() const;    ///< m/q (g)
  long long n_cells() const;   ///< N q
  double stiffness() const { return k1 / m0; }  ///< K1/m0 (dyn/cm)
  double mean_weight() const { return 0.5 * (1.0 + restitution * restitution); }  ///< D̄
  /// Long-wave sound speed of the packed column (cm/s): contact d √(K1/(m0 m)); kernel
  /// √(K1 D̄ ρ d³/(3 m m0)) at ρ = 2/d (the bottom of the hydrostatic column).
  double sound_speed() const;
};
/// Throws InvalidArgument naming the field.
void validate(const Params& p);

/// m0 of the kernel closure for which the hydrostatic column is N d tall (docs/methods/bsr.md, eq. H):
/// 2 K1 D̄ d / (3 m g N). The contact closure needs no such factor (m0 = 1).
double hydrostatic_m0(const Params& p);

/// Positions x_i (lab, cm) and momenta p_i (g cm/s) of the cells, at time t (s).
struct State {
  double t = 0.0;
  std::vector<double> x, p;
};

// ---- The elastic Hamiltonian (public API; docs/methods/bsr.md "The elastic Hamiltonian") -----------------
/// H(x, p; t) = Σ p_i²/(2 m/q) + V_closure(x) + V_floor(x, y0(t)) + V_top(x) + Σ (m/q) g x_i (erg),
/// with the conservative weight D̄ (= 1 for e = 1). With e = 1, no drag and a fixed floor (or none)
/// this is the conserved energy of the lattice; velocity Verlet conserves it to O((ω Δt)²),
/// bounded, and `shadow_energy` to round-off while the forces are linear in x (docs/methods/bsr.md).
/// Potentials: contact V = Σ_i (1/q) ½ (K1/m0) D̄ (d − q s_i)₊², s_i = x_{i+1} − x_i; floor mirror
/// half-bond ½ (1/q) ½ (K1/m0) D̄ (d − 2q (x_0 − y0))₊². Kernel V = Σ_{i<j} φ(x_j − x_i) + ½ Σ_{i,j}
/// φ(x_i + x_j − 2 y0), φ(z) = ½ (K1/m0) D̄ q⁻² (d − |z|)₊².
double hamiltonian(const Params& p, const std::vector<double>& x, const std::vector<double>& mom, double t = 0.0);
/// ∂H/∂x_i (dyn) and ∂H/∂p_i (cm/s) at (x, p; t); both vectors are resized to N q.
void hamiltonian_gradient(const Params& p, const std::vector<double>& x, const std::vector<double>& mom, double t,
                          std::vector<double>& dh_dx, std::vector<double>& dh_dp);
/// The potential part of H alone (erg) and the conservative force −∂V/∂x (dyn); `floor_force` gets
/// the force the floor (mirror) exerts on the column (dyn, >= 0 for the contact closure).
double potential(const Params& p, const std::vector<double>& x, double t, std::vector<double>* force = nullptr,
                 double* floor_force = nullptr);
/// H − (Δt²/8) Σ_i (∂V/∂x_i)²/(m/q): the quantity velocity Verlet conserves exactly when the force is
/// linear in x (all contacts closed, none opening), so it tests the integrator to round-off (erg).
double shadow_energy(const Params& p, const State& s, double dt);
/// Total momentum Σ p_i (g cm/s).
double total_momentum(const State& s);
/// Centre of mass height (cm) and velocity (cm/s).
double com_height(const State& s);
double com_velocity(const Params& p, const State& s);

/// The column packed and at rest on the floor: the contact closure's exact discrete equilibrium
/// (each bond carries the weight above it; docs/methods/bsr.md), or for the kernel closure the cells at
/// their mass coordinate of the hydrostatic profile ρ0 = (2/d)(1 − ξ/(N d)) (relax it with
/// `relax`). Without a floor or gravity: cells evenly spaced at d/q from the floor position.
State initial_state(const Params& p);

/// Sphere centre heights (lab, cm): sphere k at mass coordinate k + ½, interpolated in the cells
/// ordered by height (the kernel closure lets cells pass each other).
std::vector<double> sphere_centres(const Params& p, const State& s);

/// Largest stable step (s): Δt = 2 courant / ω, ω² the Gershgorin bound on the largest eigenvalue of
/// the loading stiffness (weight 1) over the cell mass at the current configuration (contact:
/// ω = 2 q √(K1/(m0 m)), i.e. Δt = courant (d/q)/c); capped at 1e-4 s.
double time_step(const Params& p, const State& s, double courant);
/// One Strang-split step: dissipation Δt/2, velocity Verlet Δt with the conservative (D̄) forces,
/// dissipation Δt/2 (the pairwise impulses conserve momentum and never add kinetic energy).
/// Throws InvalidArgument if dt <= 0.
void step(const Params& p, State& s, double dt);

/// Per-tap events of the centre of mass, with the DEM's definitions (dem::SectionTracker, docs/dem.md
/// "Section events"; docs/methods/bsr.md section 6): take-off, the first step with zero floor force that
/// starts a flight (the force stays 0 for RunOptions::min_flight; shorter separations are counted as
/// chatter); apex, the highest centre of mass of that flight; impact, the first step with a positive
/// floor force after it (possibly after the next tap's start). Times to the step (Δt ≲ 1e-6 s).
struct TapEvents {
  long long tap = 0;
  double t_start = 0.0;   ///< tap start (s)
  long long chatters = 0;  ///< separations shorter than min_flight in the tap's window
  bool took_off = false, reached_apex = false, landed = false;
  double t_takeoff = 0.0, y_takeoff = 0.0, v_takeoff = 0.0;  ///< s, cm, cm/s
  double t_apex = 0.0, y_apex = 0.0;                         ///< s, cm
  double t_impact = 0.0, y_impact = 0.0, v_impact = 0.0;     ///< s, cm, cm/s
};

/// Options of a run.
struct RunOptions {
  double duration = 0.5;          ///< s
  double output_interval = 5e-4;  ///< s; steps are equal inside an interval and land on it
  double courant = 0.25;          ///< of time_step, in (0, 1] (0.5 gained energy on a bouncing contact, docs/methods/bsr.md)
  double min_flight = 5e-4;       ///< s: a separation from the floor shorter than this is chatter, not a flight (as the DEM's)
  long long max_steps = 200000000;
};
void validate(const RunOptions& o);

/// Records at t0 and every output time (lab frame).
struct RunResult {
  Status status = Status::not_run;
  std::string message;
  long long steps = 0;
  long long cells = 0;
  double wall_seconds = 0.0;
  std::vector<double> times, floor_y;  ///< s, cm
  std::vector<double> centres;         ///< rows of N sphere-centre heights (cm), flattened
  std::vector<double> ke, energy;      ///< kinetic energy and H (erg)
  std::vector<double> floor_force;     ///< floor force on the column (dyn)
  std::vector<TapEvents> events;       ///< one per tap started before the end
  State final_state;
};
/// Runs from s0. A non-finite state or two contact-closure neighbours crossing (ρ <= 0) stops with
/// status non_finite and a message; the records so far are kept.
RunResult run(const Params& p, const State& s0, const RunOptions& o);
/// The per-tap events of a run (the same as run(p, s0, o).events).
std::vector<TapEvents> tap_events(const Params& p, const State& s0, const RunOptions& o);

/// Relaxation to the static column: fixed floor, drag γ for `duration`, then at rest.
struct RelaxResult {
  State state;
  Status status = Status::not_run;  ///< ok if the centres moved <= tolerance·d over the last 0.05 s
  double change = 0.0;              ///< max centre displacement over the last 0.05 s / d
  long long steps = 0;
};
RelaxResult relax(const Params& p, const State& s0, double duration = 1.0, double drag = 0.0, double tolerance = 1e-3);

}  // namespace tapdyn::bsr::lagrangian
