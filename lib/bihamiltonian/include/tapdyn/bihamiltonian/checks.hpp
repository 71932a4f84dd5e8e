// SPDX-License-Identifier: MIT
#pragma once
/// Numerical checks of a (bi-)Hamiltonian structure. Each returns a residual scaled to the
/// size of the terms it sums (so 1e-12 means "cancels to 1e-12 of its own terms") and
/// PASS/FAIL against a tolerance whose origin the row states:
///   skew-symmetry      max |P_ij + P_ji| / max (|P_ij| + |P_ji|)
///   Jacobi             max |J^{ijk}| / max S^{ijk}, J^{ijk} = Σ_l (P^{il}∂_l P^{jk} + P^{jl}∂_l P^{ki}
///                      + P^{kl}∂_l P^{ij}), S the same sum of absolute values
///   compatibility      the Jacobi residual of P0 + λP1 for several λ (the Schouten bracket
///                      [P0, P1] vanishes iff this holds for all λ, given Jacobi of each)
///   Lenard–Magri       max_i |(P1∇H_k − P0∇H_{k+1})_i| / max_i Σ_j (|P1_ij ∂_j H_k| + |P0_ij ∂_j H_{k+1}|)
///   involution         |∇H_iᵀ P ∇H_j| / Σ_ab |∂_a H_i P_ab ∂_b H_j|
///   conservation       max_t |H_k(t) − H_k(0)| / magnitude(H_k)(0) along ẋ = P∇H by
///                      Gauss–Legendre (s = 3, order 6)
/// F. Magri, J. Math. Phys. 19, 1156 (1978); P. J. Olver, Applications of Lie Groups to
/// Differential Equations (Springer 1993), Ch. 7. See also: systems.hpp, docs/bihamiltonian.md.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tapdyn/bihamiltonian/poisson.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::bihamiltonian {

/// Round-off tolerance of the algebraic checks with analytic or AD derivatives (derived):
/// each residual is a sum of at most n² products of exact-to-round-off factors, so its
/// error is ≲ n·ε relative to the terms; n ≤ 64 gives ≈ 1.4e-14, and 1e-12 leaves a
/// margin of 70 while a genuine defect (a wrong coefficient) gives O(1e-2 … 1).
inline constexpr double roundoff_tolerance = 1e-12;
/// The same checks with finite-difference ∂P (derived): central differences with
/// h = ∛ε·max(1,|x|) err by ≈ ε^{2/3}·|∂³P|/|∂P| ≈ 4e-11 relative; 1e-6 allows curvature (house style).
inline constexpr double finite_difference_tolerance = 1e-6;
/// Conservation along a Gauss–Legendre (s = 3) trajectory (the target; derived bound:
/// the global error of an order-6 method is C·T·h⁶, and our defaults have h⁶ ≲ 1e-12).
inline constexpr double conservation_tolerance = 1e-10;

/// A system to check: one or two structures, a list of functions (a Lenard–Magri chain
/// when lenard is true), how to draw sample points, and the flow.
struct CheckedSystem {
  std::string name;         ///< e.g. "toda"
  std::string description;  ///< one line with parameters and units
  int dimension = 0;        ///< n
  std::vector<PoissonStructure> structures;  ///< P0 (and P1)
  std::vector<Function> functions;           ///< the chain H_k, H_{k+1}, … or the invariants, each named
  bool lenard = false;  ///< check P1∇f_i = P0∇f_{i+1} for consecutive functions
  /// Pairs (i, j) of `functions` indices whose bracket is not expected to vanish (e.g. the
  /// vortex impulses {Q, P} = Σγ): reported as INFO, not checked. Empty: all pairs checked.
  std::vector<std::pair<int, int>> non_involutive;
  /// Structures whose Jacobi identity is reported but not checked (INFO), with the reason
  /// (e.g. a truncated spectral operator that is not a Poisson tensor on the grid).
  std::vector<std::pair<int, std::string>> jacobi_info;
  /// Algebraic tolerance (roundoff_tolerance unless the system's gradients carry a
  /// discretisation error, as KdV's products on a grid) and its origin.
  double algebraic_tolerance = roundoff_tolerance;
  std::string algebraic_origin = "derived: n*eps round-off of sums of exact-to-round-off terms";
  /// Sample points used by the Jacobi and compatibility checks (0: all); their cost is
  /// O(n⁴) a point, so a large grid (KdV) uses a few.
  int max_jacobi_samples = 0;
  std::function<Eigen::VectorXd(std::uint64_t)> sample;  ///< a phase-space point from a seed
  Eigen::VectorXd initial;  ///< start of the conservation trajectory
  int flow_structure = 0;   ///< the flow is ẋ = P_flow_structure ∇ functions[flow_function]
  int flow_function = 0;
  double dt = 1e-2;         ///< Gauss–Legendre step (system time units)
  double duration = 10.0;   ///< trajectory length (system time units)
  /// Functions (indices) expected to be conserved only up to the spatial discretisation
  /// (e.g. KdV's cubic invariants on a grid) with their tolerance and its origin.
  std::vector<std::pair<int, std::pair<double, std::string>>> conservation_overrides;
  std::vector<std::string> notes;  ///< references and caveats for the report
};

/// Options of run_checks.
struct CheckOptions {
  int samples = 20;             ///< sampled phase-space points for the algebraic checks
  std::uint64_t seed = 1;       ///< seed of the sample points (point s uses seed + s)
  std::vector<double> lambdas{-2.0, -0.5, 0.5, 1.0, 3.0};  ///< λ of P0 + λP1
  bool trajectory = true;       ///< run the conservation check
};
void validate(const CheckOptions& o);

/// One line of the report.
struct CheckRow {
  std::string check;      ///< e.g. "jacobi", "lenard", "involution", "conservation"
  std::string subject;    ///< e.g. "P1", "k=2", "H1,H3 in P0"
  double residual = 0.0;  ///< scaled residual (max over samples or over the trajectory)
  double tolerance = 0.0;
  std::string verdict;    ///< "PASS", "FAIL" or "INFO" (reported, not checked)
  std::string origin;     ///< where the tolerance comes from
};

struct CheckReport {
  Status status = Status::not_run;  ///< ok when every checked row passes; not_converged if the integrator failed
  std::string message;
  std::string system;
  std::vector<CheckRow> rows;
  int failures = 0;
  double time_reached = 0.0;  ///< end time of the conservation trajectory
  long long steps = 0;        ///< Gauss–Legendre steps done
};

// Single checks (max over the points given). Residual definitions: see the file comment.
double skew_residual(const PoissonStructure& p, const std::vector<Eigen::VectorXd>& points);
double jacobi_residual(const PoissonStructure& p, const std::vector<Eigen::VectorXd>& points);
double lenard_residual(const PoissonStructure& p0, const PoissonStructure& p1, const Function& hk,
                       const Function& hk1, const std::vector<Eigen::VectorXd>& points);
double involution_residual(const PoissonStructure& p, const Function& f, const Function& g,
                           const std::vector<Eigen::VectorXd>& points);

/// The drift of each function along ẋ = P∇H (Gauss–Legendre s = 3, fixed step).
struct ConservationResult {
  Status status = Status::not_run;
  std::string message;
  std::vector<double> drift;  ///< max_t |H_k(t) − H_k(0)| / magnitude(H_k)(x0), per function
  double time_reached = 0.0;
  long long steps = 0;
};
ConservationResult conservation(const PoissonStructure& p, const Function& h, const std::vector<Function>& functions,
                                const Eigen::VectorXd& x0, double dt, double duration);

/// Every check that applies to the system.
CheckReport run_checks(const CheckedSystem& system, const CheckOptions& options = {});

/// The report as an aligned text table (check, subject, residual, tolerance, verdict).
std::string format_report(const CheckReport& report);

/// Data-file form (docs/formats.md style): rows "check subject residual tolerance verdict",
/// the residuals written shortest round-trip; the columns; and the provenance entries
/// (system, structures, functions, options, status, tolerance origins, references).
std::string report_body(const CheckReport& report);
const std::vector<std::string>& report_columns();
void describe(const CheckedSystem& system, const CheckOptions& options, const CheckReport& report, Provenance& p);

}  // namespace tapdyn::bihamiltonian
