// SPDX-License-Identifier: MIT
#pragma once
/// The one-dimensional BSR integro-PDE of a tapped column (paper eq. 8), in the floor frame,
/// on a uniform grid: central differences, trapezoidal kernel quadrature, SSP-RK3 (Shu–Osher).
/// Derivation and every modelling choice: docs/bsr.md. Units: cm, g, s.
/// C.-W. Shu and S. Osher, J. Comput. Phys. 77, 439 (1988), doi:10.1016/0021-9991(88)90177-5.
/// See also: tapdyn::dem::run (the DEM of the same column).
#include <functional>
#include <string>
#include <vector>

#include "tapdyn/bsr/lagrangian.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/floor.hpp"

namespace tapdyn::bsr {

/// Boundary condition at the top of the grid.
enum class TopBoundary {
  vacuum,  ///< ρ = 0 beyond the top, u extrapolated quadratically (the free column; default)
  mirror,  ///< a reflecting wall: ρ even, u odd about the top (tests, manufactured solutions)
};

/// Physical and numerical parameters. ρ is a number density of sphere centres (1/cm), ∫ρ dy = N.
struct BsrParams {
  double diameter = 0.2;        ///< d = 2r (cm)
  double density = 2.5;         ///< sphere material density (g/cm³); m = density·πd³/6
  double k1 = 1e8;              ///< Walton–Braun loading stiffness K1 (dyn/cm)
  double restitution = 0.9;     ///< e in (0, 1]; separating pairs interact with weight e² (docs/bsr.md)
  double gravity = 981.0;       ///< g (cm/s²)
  double dissipation_velocity = 0.1;  ///< v_D (cm/s): σ(w) of eq. (8) smoothed to tanh(w/v_D); 0: the sign function (docs/bsr.md)
  double m0 = 1.0;              ///< dimensionless fitting factor: kernel prefactor K1/(m m0)
  bool interaction = true;      ///< false: the kernel is off (free fall tests)
  double drag = 0.0;            ///< γ (1/s) of an added drag −γ u (floor frame); 0 except for relax_column (docs/bsr.md)
  Floor floor;             ///< floor motion y0(t); the solver works in the floor frame
  double height = 4.0;          ///< grid top above the floor (cm)
  long long cells_per_radius = 5;  ///< r/h (integer, so the kernel support ±2r falls on grid points)
  double hyperviscosity = 1.0 / 32.0;  ///< κ of the 4th-difference damping −κ c/h Δ⁴ (docs/bsr.md)
  double edge_fraction = 0.05;  ///< faces next to cells with ρ < this × max ρ use the Rusanov flux (docs/bsr.md)
  double vacuum_fraction = 1e-4;  ///< cells with ρ < this × max ρ are vacuum: u copied from the nearest cell with mass
  TopBoundary top = TopBoundary::vacuum;
  /// Optional source terms (manufactured solutions): added to u_t and ρ_t at (ξ, t), ξ floor frame.
  std::function<double(double, double)> source_u, source_rho;

  double radius() const { return 0.5 * diameter; }
  double cell() const { return radius() / static_cast<double>(cells_per_radius); }  ///< h (cm)
  long long n_cells() const;                                                       ///< ⌈height/h⌉
  double mass() const;         ///< m (g)
  double kernel_prefactor() const;  ///< K1/(m m0) (1/s²)
};
/// Throws InvalidArgument naming the field.
void validate(const BsrParams& p);

/// Grid state, floor frame ξ = y − y0(t): cell i has centre ξ_i = (i + ½)h.
struct BsrState {
  double t = 0.0;              ///< time (s)
  std::vector<double> rho;     ///< ρ_i (1/cm)
  std::vector<double> u;       ///< u_i (cm/s), relative to the floor
  std::vector<double> markers; ///< Lagrangian markers ξ_k (cm), floor frame
};

/// Cell-centre position ξ_i (cm).
double cell_centre(const BsrParams& p, long long i);
/// ρ0 of docs/bsr.md: the hydrostatic profile (2/d)(1 − ξ/H) on [0, H], H = N d, 0 above; ∫ρ0 = N.
double initial_density(double xi, long long n_spheres, double diameter);
/// m0 for which the hydrostatic column of N spheres is N d tall (docs/bsr.md, eq. H):
/// m0 = 2 K1 D̄ d / (3 m g N), D̄ = (1 + e²)/2. Throws InvalidArgument if g = 0.
double hydrostatic_m0(const BsrParams& p, long long n_spheres);
/// Column of N spheres at rest in the lab (u = −ẏ0(0⁺) in the floor frame), markers at the centres
/// (k + ½)d. Throws InvalidArgument if the column (plus one d) does not fit below `height`.
BsrState initial_state(const BsrParams& p, long long n_spheres);

/// Weight D(w) of a pair with separating speed w (w < 0: approaching): 1 approaching, e² separating,
/// D = D̄ − ((1 − e²)/2) σ(w), D̄ = (1 + e²)/2, with σ = tanh(w/v_D) for v_D > 0 and the sign function
/// for v_D = 0 (docs/bsr.md). A binary encounter with this law has restitution e (exactly for v_D = 0).
double pair_weight(double w, double restitution, double dissipation_velocity);

/// Settings of the relaxation to the discrete static equilibrium (docs/bsr.md, "The static equilibrium").
struct RelaxOptions {
  double drag = 0.0;      ///< γ (1/s); 0: 2 ω1 = π √(g H)/H, ω1 the fundamental of the hydrostatic column of height H
  double duration = 1.0;  ///< relaxation time (s): the slowest (overdamped) mode decays like exp(−ω1² t/γ), ~17 e-folds for Fig. 4
  double courant = 0.5;
  /// Convergence check: the profile change max|ρ(T) − ρ(T − check_interval)| / max ρ over the last
  /// interval of the run (T = duration; the whole run if shorter) must be <= tolerance, else the
  /// status is not_converged. The run is not shortened. Fig. 4 column (cpr 5), change per 0.05 s:
  /// 7e-2 in the first, 3e-4 by 0.3 s, then 1e-4–5e-4 (the O(h) motion of the free-top edge
  /// layer never stops); so 1e-3.
  double check_interval = 0.05;  ///< s
  double tolerance = 1e-3;
};
/// Result of relax_column.
struct RelaxResult {
  BsrState state;                   ///< t = 0, u = −ẏ0(0⁺) (at rest in the lab), the start's markers
  Status status = Status::not_run;  ///< ok; not_converged (profile still changing); non_finite if it blew up
  double profile_change = 0.0;      ///< max|Δρ|/max ρ over the last check interval (RelaxOptions)
  double profile_interval = 0.0;    ///< the interval actually compared (s): check_interval, or the whole run if shorter
  double time = 0.0;                ///< relaxation time used (s)
  double drag = 0.0;                ///< γ used (1/s)
  double residual_velocity = 0.0;   ///< max|u| over cells with ρ >= edge_fraction × max ρ at the end (cm/s)
  double kinetic_energy = 0.0;      ///< ½ m Σ ρ u² h at the end (erg)
  long long steps = 0;
};
/// The static equilibrium of the discrete model: from `start` (cells of p; usually initial_state),
/// integrates with a fixed floor, no source terms and the drag −γ u for `duration`, then sets the
/// column at rest. Why not a direct solve of A_i = g: the antisymmetric kernel sum annihilates the
/// checkerboard (−1)^i, so that linear system is singular in the interior; the scheme's
/// hyperviscosity selects the smooth member (docs/bsr.md, section 1).
RelaxResult relax_column(const BsrParams& p, const BsrState& start, const RelaxOptions& o);

/// Fastest signal speed max|u| + c, c = √(K1 ρmax d³ D̄/(3 m m0)) the long-wave sound speed (cm/s).
double signal_speed(const BsrState& s, const BsrParams& p);
/// Largest step allowed at Courant number `courant`: courant·h/signal_speed (s).
double max_time_step(const BsrState& s, const BsrParams& p, double courant);
/// Largest Courant number `advance` accepts (SSP-RK3 with central differences: imaginary-axis limit √3).
inline constexpr double max_courant = 1.0;

/// One SSP-RK3 step of ρ, u and the markers; no floor velocity jumps inside (run() handles them).
/// Throws InvalidArgument if dt <= 0 or dt exceeds max_time_step(s, p, max_courant) (refused).
void advance(BsrState& s, const BsrParams& p, double dt);

/// Options of a run.
struct RunOptions {
  double duration = 0.5;          ///< simulated time (s)
  double output_interval = 5e-4;  ///< time between records (s)
  double courant = 0.5;           ///< Courant number of the automatic step, in (0, max_courant]
  double negative_density_tolerance = 1e-3;  ///< stop when ρ < −tol·max ρ0 (relative; docs/bsr.md)
  bool record_fields = true;      ///< keep ρ and u at every output time
  long long max_steps = 100000000;  ///< step limit
};
void validate(const RunOptions& o);

/// Result of a run: records at t = 0 and every output time (lab frame where stated).
struct RunResult {
  Status status = Status::not_run;
  std::string message;
  long long steps = 0;
  long long cells = 0;
  double wall_seconds = 0.0;
  double min_density = 0.0;         ///< smallest ρ_i seen at any step (1/cm); undershoots at vacuum edges
  std::vector<double> times;        ///< output times (s)
  std::vector<double> floor_y;      ///< y0 at output times (cm)
  std::vector<double> markers;      ///< rows of N lab heights y0 + ξ_k (cm), flattened
  std::vector<double> ke;           ///< lab kinetic energy ½ m Σ ρ_i (u_i + ẏ0)² h (erg)
  std::vector<double> mass;         ///< Σ ρ_i h at output times (number of spheres)
  std::vector<double> rho, u;       ///< rows of n_cells values at output times (u lab frame)
  BsrState final_state;
  std::vector<lagrangian::TapEvents> events;  ///< per-tap events (the Lagrangian scheme through run_case; empty here)
  double cell_steps_per_second() const;
};

/// Runs from `s0` (usually initial_state). Validates (InvalidArgument). Non-finite or negative density
/// stops with status non_finite and a message naming the time and ξ; the records so far are kept.
RunResult run(const BsrParams& p, const BsrState& s0, const RunOptions& o);

/// Σ ρ_i h (number of spheres).
double total_mass(const BsrState& s, const BsrParams& p);
/// Mass coordinate M(ξ) = ∫_0^ξ ρ, the cell sums with linear interpolation inside a cell.
double mass_coordinate(const BsrState& s, const BsrParams& p, double xi);

}  // namespace tapdyn::bsr
