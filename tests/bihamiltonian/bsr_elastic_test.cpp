// SPDX-License-Identifier: MIT
// The elastic, unforced BSR column in mass coordinates (contact closure, e = 1) on a ring:
// which invariants it keeps. Findings, not tuned: docs/bihamiltonian.md.
#include <cmath>

#include "bihamiltonian/support.hpp"
#include "support/catch.hpp"
#include "tapdyn/bihamiltonian/systems.hpp"

using namespace tapdyn::bihamiltonian;
using tapdyn::testing::residual;
using tapdyn::testing::worst;

namespace {
constexpr double conserved = 1e-10;  // issue target (GL s = 3)
}

TEST_CASE("bsr-elastic, contacts closed: a linear ring, H, momentum and every mode energy conserved", "[physics]") {
  const auto sys = bsr_elastic(4, 2, 0.01, 0.5);
  const auto r = run_checks(sys, {.samples = 10});
  INFO(format_report(r));
  REQUIRE(r.status == tapdyn::Status::ok);
  CHECK(residual(r, "jacobi", "P0(analytic)") == 0.0);
  CHECK(worst(r, "involution") <= 1e-12);  // E_m, H, Ptot commute while every contact is closed (sample points are)
  CHECK(worst(r, "conservation") <= conserved);
  CHECK(r.failures == 0);
}

TEST_CASE("bsr-elastic, contacts opening: H and momentum kept, the mode energies are not invariants", "[physics]") {
  auto sys = bsr_elastic(4, 2, 0.01, 3.0);
  const auto r = run_checks(sys, {.samples = 10});
  INFO(format_report(r));
  REQUIRE(r.status == tapdyn::Status::ok);
  CHECK(residual(r, "conservation", "Ptot|x'=P0.dH") <= conserved);  // linear: GL keeps it to round-off
  // H is C¹ only (the one-sided (d − q s)₊² has a jump in its second derivative); Gauss–Legendre
  // loses its order at each contact event. Measured 2.6e-5 at ω h = 0.05 and 1.8e-6 at h/4
  // (observed order 1.93, 2026-12-17): it must fall with h at an order of at least 1.5 (a bug in
  // the gradient would leave an O(1) drift that does not fall).
  const double e1 = residual(r, "conservation", "H|x'=P0.dH");
  sys.dt /= 4.0;
  sys.duration = 4000 * 4 * sys.dt;  // the same time span
  const auto r4 = run_checks(sys, {.samples = 1});
  const double e4 = residual(r4, "conservation", "H|x'=P0.dH");
  CAPTURE(e1, e4);
  CHECK(std::log(e1 / e4) / std::log(4.0) > 1.5);
  // The normal-mode energies of the closed ring exchange energy: O(1) changes.
  CHECK(residual(r, "conservation", "E1|x'=P0.dH") > 1e-2);
}
