// SPDX-License-Identifier: MIT
// BSR solver: validation, CFL refusal, free fall, mass conservation, manufactured-solution orders,
// markers against the mass coordinate.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/catch.hpp"
#include "tapdyn/bsr/bsr.hpp"
#include "tapdyn/core/error.hpp"

using namespace tapdyn;
using namespace tapdyn::bsr;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double pi = std::numbers::pi;

/// The Fig. 4 column (10 spheres, e = 0.98, a tap a = d at t = 0), coarse grid for speed.
BsrParams fig4_params(long long cells_per_radius) {
  BsrParams p;
  p.restitution = 0.98;
  p.dissipation_velocity = 1.0;  // the v_D at which this file's limits were measured
  p.floor.motion = tapdyn::FloorMotion::single_tap;
  p.floor.amplitude = 0.2;
  p.floor.duration = 0.05;
  p.height = 3.0;
  p.cells_per_radius = cells_per_radius;
  p.m0 = hydrostatic_m0(p, 10);
  return p;
}

/// Manufactured solution on [0, L] with mirror walls: ρ = A + B cos κy T(t), u = U sin κy S(t),
/// T = 1 + ½ sin ωt, S = cos ωt, κ = 2π/L; e = 1 so the kernel weight is 1 and its integral is exact:
/// ∫ρ(y+z)σ(z)(2r − |z|)dz = −2 B T sin κy (2r/κ − sin(2rκ)/κ²).
struct Manufactured {
  double A = 5.0, B = 1.0, U = 5.0, omega = 100.0, L = 0.8;
  double kappa() const { return 2.0 * pi / L; }
  double T(double t) const { return 1.0 + 0.5 * std::sin(omega * t); }
  double S(double t) const { return std::cos(omega * t); }
  double rho(double y, double t) const { return A + B * std::cos(kappa() * y) * T(t); }
  double u(double y, double t) const { return U * std::sin(kappa() * y) * S(t); }
  BsrParams params(long long cpr) const {
    BsrParams p;
    p.k1 = 1e3;  // soft, so the sound speed (~36 cm/s) is comparable to U and steps stay few
    p.restitution = 1.0;
    p.height = L;
    p.cells_per_radius = cpr;
    p.top = TopBoundary::mirror;
    const Manufactured m = *this;
    const double C = p.kernel_prefactor(), r2 = p.diameter, g = p.gravity;
    p.source_rho = [m](double y, double t) {
      const double k = m.kappa();
      const double rt = m.B * std::cos(k * y) * 0.5 * m.omega * std::cos(m.omega * t);
      const double ry = -m.B * k * std::sin(k * y) * m.T(t);
      const double uy = m.U * k * std::cos(k * y) * m.S(t);
      return rt + ry * m.u(y, t) + m.rho(y, t) * uy;
    };
    p.source_u = [m, C, r2, g](double y, double t) {
      const double k = m.kappa();
      const double ut = -m.U * std::sin(k * y) * m.omega * std::sin(m.omega * t);
      const double uy = m.U * k * std::cos(k * y) * m.S(t);
      const double integral = -2.0 * m.B * m.T(t) * std::sin(k * y) * (r2 / k - std::sin(r2 * k) / (k * k));
      const double a_int = -C * integral;
      return ut + m.u(y, t) * uy + g - a_int;
    };
    return p;
  }
  BsrState initial(const BsrParams& p) const {
    BsrState s;
    for (long long i = 0; i < p.n_cells(); ++i) {
      s.rho.push_back(rho(cell_centre(p, i), 0.0));
      s.u.push_back(u(cell_centre(p, i), 0.0));
    }
    return s;
  }
  double error(const BsrState& s, const BsrParams& p) const {
    double e = 0.0;
    for (long long i = 0; i < p.n_cells(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      e = std::max(e, std::abs(s.rho[k] - rho(cell_centre(p, i), s.t)) / A);
      e = std::max(e, std::abs(s.u[k] - u(cell_centre(p, i), s.t)) / U);
    }
    return e;
  }
};

BsrState run_fixed(const BsrParams& p, BsrState s, double t_end, long long steps) {
  const double dt = t_end / static_cast<double>(steps);
  for (long long n = 0; n < steps; ++n) advance(s, p, dt);
  return s;
}

/// A run of `duration` (s) recording every `interval` (s), without the fields.
RunResult run_without_fields(const BsrParams& p, const BsrState& s, double duration, double interval) {
  RunOptions o;
  o.duration = duration;
  o.output_interval = interval;
  o.record_fields = false;
  return run(p, s, o);
}
}  // namespace

TEST_CASE("BSR parameters and options are validated, naming the field", "[unit]") {
  BsrParams p;
  p.m0 = -1.0;
  REQUIRE_THROWS_WITH(validate(p), Contains("BsrParams::m0") && Contains("must be > 0"));
  p = BsrParams{};
  p.restitution = 1.5;
  REQUIRE_THROWS_WITH(validate(p), Contains("BsrParams::restitution"));
  RunOptions o;
  o.courant = 2.0;
  REQUIRE_THROWS_WITH(validate(o), Contains("RunOptions::courant"));
  p = BsrParams{};
  p.height = 1.0;
  REQUIRE_THROWS_WITH(initial_state(p, 10), Contains("BsrParams::height"));
}

TEST_CASE("The initial density has the column's mass N and its top at N d", "[unit]") {
  const BsrParams p = fig4_params(5);
  const BsrState s = initial_state(p, 10);
  // Midpoint sums of a linear profile whose end falls on a cell face are exact up to round-off.
  CHECK_THAT(total_mass(s, p), WithinAbs(10.0, 1e-12));
  CHECK(initial_density(2.0 + 1e-9, 10, 0.2) == 0.0);
  CHECK_THAT(initial_density(0.0, 10, 0.2), WithinAbs(10.0, 1e-12));  // 2/d at the floor
}

TEST_CASE("advance refuses a step beyond the Courant limit", "[unit]") {
  const BsrParams p = fig4_params(3);
  BsrState s = initial_state(p, 10);
  const double limit = max_time_step(s, p, max_courant);
  REQUIRE_THROWS_WITH(advance(s, p, 1.01 * limit), Contains("Courant limit"));
  REQUIRE_THROWS_WITH(advance(s, p, 0.0), Contains("must be > 0"));
  REQUIRE_NOTHROW(advance(s, p, 0.99 * limit));
}

TEST_CASE("Free fall with the interaction off: u = -g t, markers at -g t^2/2, mass unchanged", "[physics]") {
  BsrParams p;
  p.interaction = false;
  p.height = 4.0;
  p.cells_per_radius = 4;
  BsrState s = initial_state(p, 10);
  for (double& m : s.markers) m += 1.0;  // lift the column 1 cm off the floor
  for (long long i = 0; i < p.n_cells(); ++i)
    s.rho[static_cast<std::size_t>(i)] = initial_density(cell_centre(p, i) - 1.0, 10, p.diameter);
  const double m_start = total_mass(s, p);
  RunOptions o;
  o.duration = 0.02;
  o.output_interval = 0.01;
  const RunResult r = run(p, s, o);
  REQUIRE(r.status == tapdyn::Status::ok);
  const double t = r.final_state.t, g = p.gravity;
  double worst_u = 0.0;
  for (long long i = 0; i < p.n_cells(); ++i)
    if (cell_centre(p, i) > 0.5)  // away from the floor's mirror image (it never enters a falling column)
      worst_u = std::max(worst_u, std::abs(r.final_state.u[static_cast<std::size_t>(i)] + g * t));
  double worst_marker = 0.0;
  for (std::size_t k = 0; k < s.markers.size(); ++k)
    worst_marker = std::max(worst_marker, std::abs(r.final_state.markers[k] - (s.markers[k] - 0.5 * g * t * t)));
  CAPTURE(worst_u, worst_marker);
  // Round-off: u = −g t is a polynomial of degree 1 that RK3 integrates exactly, ~100 steps of 1e-16·20 cm/s.
  CHECK(worst_u < 1e-10);
  CHECK(worst_marker < 1e-12);  // degree-2 marker path, exact under RK3
  CHECK_THAT(total_mass(r.final_state, p), WithinAbs(m_start, 1e-12 * m_start));
}

TEST_CASE("Mass is conserved to round-off through a tap (Fig. 4 column)", "[physics]") {
  const BsrParams p = fig4_params(3);
  const BsrState s = initial_state(p, 10);
  const RunResult r = run_without_fields(p, s, 0.06, 0.01);
  INFO(r.message);
  REQUIRE(r.status == tapdyn::Status::ok);
  double worst = 0.0;
  for (double m : r.mass) worst = std::max(worst, std::abs(m - r.mass.front()) / r.mass.front());
  CAPTURE(worst, r.steps);
  // Flux form with odd fluxes at the floor and an empty top: telescoping sums, only round-off.
  CHECK(worst < 1e-10);
}

TEST_CASE("Manufactured solution: second order in space", "[physics]") {
  const Manufactured m;
  const double t_end = 0.02;
  double prev = 0.0;
  std::vector<double> errors, orders;
  for (long long cpr : {4, 8, 16, 32}) {
    const BsrParams p = m.params(cpr);
    BsrState s = m.initial(p);
    // Courant 0.1: the O(Δt³) time error stays far below the O(h²) space error.
    const double dt0 = max_time_step(s, p, 0.1);
    const auto steps = static_cast<long long>(std::ceil(t_end / dt0));
    s = run_fixed(p, s, t_end, steps);
    const double e = m.error(s, p);
    errors.push_back(e);
    if (prev > 0.0) orders.push_back(std::log2(prev / e));
    prev = e;
  }
  CAPTURE(errors, orders);
  // Asymptotic order 2: the last ratio within ±0.2 (house style), the first may be pre-asymptotic.
  CHECK(std::abs(orders.back() - 2.0) < 0.2);
}

TEST_CASE("Manufactured solution: third order in time", "[physics]") {
  const Manufactured m;
  BsrParams p = m.params(8);
  p.hyperviscosity = 0.0;  // its speed is frozen per step, a first-order-in-time coefficient; off here
  const double t_end = 0.02;
  const BsrState s0 = m.initial(p);
  const auto n0 = static_cast<long long>(std::ceil(t_end / max_time_step(s0, p, 0.9)));
  std::vector<BsrState> runs;
  for (long long f : {1, 2, 4, 8}) runs.push_back(run_fixed(p, s0, t_end, n0 * f));
  auto diff = [](const BsrState& a, const BsrState& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.u.size(); ++i) d = std::max({d, std::abs(a.u[i] - b.u[i]), std::abs(a.rho[i] - b.rho[i])});
    return d;
  };
  std::vector<double> orders, diffs;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) diffs.push_back(diff(runs[k], runs[k + 1]));
  for (std::size_t k = 0; k + 1 < diffs.size(); ++k) orders.push_back(std::log2(diffs[k] / diffs[k + 1]));
  CAPTURE(n0, diffs, orders);
  CHECK(std::abs(orders.back() - 3.0) < 0.2);
}

TEST_CASE("Markers follow the mass coordinate to truncation error", "[physics]") {
  std::vector<double> drifts, drifts_below_top;
  for (long long cpr : {2, 4, 8}) {
    const BsrParams p = fig4_params(cpr);
    const BsrState s = initial_state(p, 10);
    const RunResult r = run_without_fields(p, s, 0.03, 0.03);
    REQUIRE(r.status == tapdyn::Status::ok);
    double drift = 0.0, below = 0.0;
    for (std::size_t k = 0; k < s.markers.size(); ++k) {
      const double dk = std::abs(mass_coordinate(r.final_state, p, r.final_state.markers[k]) -
                                 mass_coordinate(s, p, s.markers[k]));
      drift = std::max(drift, dk);
      if (k + 1 < s.markers.size()) below = std::max(below, dk);
    }
    drifts.push_back(drift);
    drifts_below_top.push_back(below);
  }
  CAPTURE(drifts, drifts_below_top);
  // Empirical (2026-12-13, x86-64 GCC 12), in units of one sphere. Measured, cpr = 2, 4, 8:
  // all markers 0.120, 0.076, 0.044 (the top marker sits in the first-order Rusanov edge zone,
  // observed order ~0.7); markers below the top 0.033, 0.031, 0.0062. Limits: measured × ~1.5.
  CHECK(drifts[2] < drifts[1]);
  CHECK(drifts[1] < drifts[0]);
  CHECK(drifts.back() < 0.07);
  CHECK(drifts_below_top.back() < 0.01);
}

TEST_CASE("The hydrostatic profile balances gravity in the column interior to truncation error", "[physics]") {
  // With m0 = hydrostatic_m0 the linear profile (2/d)(1 − ξ/Nd) balances gravity exactly wherever
  // the kernel support [ξ − 2r, ξ + 2r] lies inside the column (docs/bsr.md, eq. H). The trapezoid sum
  // of ∫ z(2r − z) dz is low by 1/J² (J = 2r/h), so the interior accelerates at −g/J²: order 2.
  // Checked at t = 0.004 s, before the adjustment at the floor and the top (docs/bsr.md) arrives
  // (sound speed ≈ 31 cm/s at mid-column, distance ≥ 0.7 cm).
  std::vector<double> speeds, orders;
  for (long long cpr : {2, 4, 8}) {
    BsrParams p = fig4_params(cpr);
    p.floor = tapdyn::Floor{};
    const BsrState s = initial_state(p, 10);
    const RunResult r = run_without_fields(p, s, 0.004, 0.004);
    REQUIRE(r.status == tapdyn::Status::ok);
    double umax = 0.0;
    for (long long i = 0; i < p.n_cells(); ++i) {
      const double xi = cell_centre(p, i);
      if (xi > 0.7 && xi < 1.3) umax = std::max(umax, std::abs(r.final_state.u[static_cast<std::size_t>(i)]));
    }
    const double J = 2.0 * static_cast<double>(cpr);
    CHECK_THAT(umax, WithinAbs(p.gravity * 0.004 / (J * J), 0.1 * p.gravity * 0.004 / (J * J)));
    if (!speeds.empty()) orders.push_back(std::log2(speeds.back() / umax));
    speeds.push_back(umax);
  }
  CAPTURE(speeds, orders);
  CHECK(std::abs(orders.back() - 2.0) < 0.2);
}
