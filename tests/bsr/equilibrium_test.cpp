// SPDX-License-Identifier: MIT
// BSR static equilibrium (relax_column), the binary-encounter restitution of the pair law.
#include <algorithm>
#include <cmath>

#include "support/catch.hpp"
#include "tapdyn/bsr/bsr.hpp"

using namespace tapdyn;
using namespace tapdyn::bsr;

namespace {

/// The Fig. 4 column at rest on a fixed floor.
BsrParams static_column(long long cells_per_radius) {
  BsrParams p;
  p.restitution = 0.98;
  p.dissipation_velocity = 1.0;  // the v_D at which this file's limits were measured
  p.height = 3.0;
  p.cells_per_radius = cells_per_radius;
  p.m0 = hydrostatic_m0(p, 10);
  return p;
}

/// Least-squares slope of ρ over cells with ξ in [a, b].
double slope(const BsrParams& p, const BsrState& s, double a, double b) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (long long i = 0; i < p.n_cells(); ++i) {
    const double x = cell_centre(p, i);
    if (x < a || x > b) continue;
    const double y = s.rho[static_cast<std::size_t>(i)];
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_CASE("A static column started from the relaxed equilibrium stays put, to truncation error", "[physics]") {
  std::vector<double> drifts, kes;
  for (long long cpr : {4, 8}) {
    const BsrParams p = static_column(cpr);
    const RelaxResult rr = relax_column(p, initial_state(p, 10), RelaxOptions{});
    REQUIRE(rr.status == tapdyn::Status::ok);
    RunOptions o;
    o.duration = 0.2;
    o.output_interval = 0.01;
    o.record_fields = false;
    const RunResult r = run(p, rr.state, o);
    REQUIRE(r.status == tapdyn::Status::ok);
    double drift = 0.0;
    for (std::size_t k = 0; k + 1 < rr.state.markers.size(); ++k)
      drift = std::max(drift, std::abs(r.final_state.markers[k] - rr.state.markers[k]));
    drifts.push_back(drift / p.diameter);
    kes.push_back(*std::max_element(r.ke.begin(), r.ke.end()));
  }
  CAPTURE(drifts, kes);
  // Truncation error of the scheme's edge treatment (first order at the free top, docs/bsr.md).
  // Measured (2026-12-13, GCC 12), cpr 4, 8: marker drift below the top 3.3 d, 0.043 d; KE max
  // 3.56, 0.078 erg (for scale: m g N d = 20.5 erg). Both fall by > 40 when h is halved (the coarse
  // grid is pre-asymptotic); limits: at least a factor 4, the finer-grid drift within 2 × measured.
  CHECK(drifts[1] < 0.25 * drifts[0]);
  CHECK(kes[1] < 0.25 * kes[0]);
  CHECK(drifts[1] < 0.085);
}

TEST_CASE("Columns started from different profiles relax to the same equilibrium, with the kernel's hydrostatic slope",
          "[physics]") {
  const long long cpr = 4;
  const BsrParams p = static_column(cpr);
  const BsrState a = initial_state(p, 10);  // the linear profile (H), height N d
  BsrState b = a;                           // a taller linear profile of the same mass, height 1.2 N d
  const double h2 = 1.2 * 10 * p.diameter;
  for (long long i = 0; i < p.n_cells(); ++i) {
    const double x = cell_centre(p, i);
    b.rho[static_cast<std::size_t>(i)] = x < h2 ? (2.0 * 10 / h2) * (1.0 - x / h2) : 0.0;
  }
  const double mb = total_mass(b, p);
  for (double& r : b.rho) r *= total_mass(a, p) / mb;
  const RelaxResult ra = relax_column(p, a, RelaxOptions{});
  const RelaxResult rb = relax_column(p, b, RelaxOptions{});
  double rmax = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.rho.size(); ++i) {
    rmax = std::max(rmax, ra.state.rho[i]);
    diff = std::max(diff, std::abs(ra.state.rho[i] - rb.state.rho[i]));
  }
  // Interior balance A = g at rest (D = D̄): the continuum slope is −3 g m m0/(K1 D̄ d³) = −(2/d)/(N d)
  // for m0 = m0_hyd; the trapezoid sum is low by 1/J² (J = 2r/h), so the discrete slope is that/(1 − 1/J²).
  const double J = 2.0 * static_cast<double>(cpr);
  const double expected = -(2.0 / p.diameter) / (10 * p.diameter) / (1.0 - 1.0 / (J * J));
  const double sa = slope(p, ra.state, 0.5, 1.2), sb = slope(p, rb.state, 0.5, 1.2);
  CAPTURE(diff / rmax, sa, sb, expected, ra.residual_velocity, rb.residual_velocity);
  // Measured (cpr 4): profiles differ by 0.0104 max ρ (at the free-top edge, where the O(h) edge flux
  // keeps ~3 cm/s of motion in a thin layer); slopes −5.07951 and −5.07944 against −5.07937 (3e-5).
  // Limits: 1.5 × the measured difference; 1e-3 on the slope (the edges' O(h) reach into [0.5, 1.2] cm).
  CHECK(diff / rmax < 0.016);
  CHECK(std::abs(sa / expected - 1.0) < 1e-3);
  CHECK(std::abs(sb / expected - 1.0) < 1e-3);
}

TEST_CASE("A binary encounter under the pair law has restitution e (Walton-Braun)", "[physics]") {
  // Two bodies meeting head on with relative speed v0 and a linear overlap force
  // k (2r − z) D(ż), z their distance: loading with weight 1, unloading with e², so the energy
  // returned is e² times that stored and the rebound speed is e v0 (Walton–Braun, K2 = K1/e²).
  auto restitution = [](double e, double vd, double v0) {
    const double k = 1e4, r2 = 0.2;  // 1/s², cm: contact time ~ π/√k ≈ 0.03 s
    double z = r2, v = -v0;
    const double dt = 1e-6;
    auto acc = [&](double zz, double vv) { return k * (r2 - zz) * pair_weight(vv, e, vd); };
    for (long long i = 0; i < 10000000; ++i) {
      // RK4 on (z, v)
      const double k1z = v, k1v = acc(z, v);
      const double k2z = v + 0.5 * dt * k1v, k2v = acc(z + 0.5 * dt * k1z, v + 0.5 * dt * k1v);
      const double k3z = v + 0.5 * dt * k2v, k3v = acc(z + 0.5 * dt * k2z, v + 0.5 * dt * k2v);
      const double k4z = v + dt * k3v, k4v = acc(z + dt * k3z, v + dt * k3v);
      z += dt / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
      v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (z >= r2 && v > 0) break;
    }
    return v / v0;
  };
  for (double e : {0.9, 0.98}) {
    // Sign function (v_D = 0): e exactly, up to the O(Δt) error of RK4 across the switch at ż = 0
    // (Δt ω ≈ 1e-4).
    CHECK(std::abs(restitution(e, 0.0, 12.6) - e) < 1e-3);
    // The smoothed switch v_D = 1 cm/s at the tap speed aπ/τ = 12.6 cm/s. Measured: 0.90055 for
    // e = 0.9, 0.98010 for e = 0.98 (the tanh lets slightly more than e² act near ż = 0). Limit 1e-3.
    const double et = restitution(e, 1.0, 12.6);
    CAPTURE(e, et);
    CHECK(std::abs(et - e) < 1e-3);
  }
}

TEST_CASE("relax_column reports whether the profile has stopped changing", "[physics]") {
  const BsrParams p = static_column(4);
  const BsrState start = initial_state(p, 10);
  // The default 1 s: converged by the profile-change criterion (RelaxOptions: 1e-3 of max ρ per
  // 0.05 s). Measured (GCC 12): 1e-10 at cpr 4 (a steady profile, though a thin top layer keeps
  // u ≈ 3.3 cm/s, so the residual velocity is no criterion); 1.9e-4 for the Fig. 4 case at cpr 5.
  const RelaxResult done = relax_column(p, start, RelaxOptions{});
  CAPTURE(done.profile_change, done.residual_velocity);
  CHECK(done.status == tapdyn::Status::ok);
  CHECK(done.profile_change <= RelaxOptions{}.tolerance);
  // 0.1 s is still inside the transient: measured change 0.023 over [0.05, 0.1] s, 23 × the
  // tolerance; the limit 10 × leaves room for other compilers.
  RelaxOptions shortened;
  shortened.duration = 0.1;
  const RelaxResult early = relax_column(p, start, shortened);
  CAPTURE(early.profile_change);
  CHECK(early.status == tapdyn::Status::not_converged);
  CHECK(early.profile_change > 10.0 * shortened.tolerance);
  // A shorter run than one interval compares with the start.
  shortened.duration = 0.01;
  CHECK(relax_column(p, start, shortened).profile_change > 0.0);
  // Bad settings are refused, naming the field.
  shortened.check_interval = 0.0;
  REQUIRE_THROWS_WITH(relax_column(p, start, shortened), Catch::Matchers::Contains("RelaxOptions::check_interval"));
}
