// SPDX-License-Identifier: MIT
// Tiny CLI runs against reviewed outputs in data/golden/, within tolerances (never bytewise).
#include <cmath>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using tapdyn::testing::run_tapdyn;
using tapdyn::testing::TempDir;

namespace {
std::string golden(const std::string& name) { return std::string(TAPDYN_SOURCE_DIR) + "/data/golden/" + name; }
}  // namespace

TEST_CASE("golden: logistic orbit diagram on periodic windows", "[unit]") {
  TempDir d("golden_sweep");
  const std::string f = d.file("s.dat");
  const auto r = run_tapdyn("sweep --system logistic --param r=2.82:3.52:8 --transient 2000 --record 8 -o '" + f + "'");
  REQUIRE(r.status == 0);
  const auto got = tapdyn::read_table_rows(f), want = tapdyn::read_table_rows(golden("sweep_logistic.tsv"));
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    REQUIRE(got[i].size() == want[i].size());
    for (std::size_t j = 0; j < got[i].size(); ++j) {
      // Periodic attractors only (r <= 3.52, away from the flips at 3 and 3.449): after 2000 iterations the points sit on the
      // cycle to round-off, so a platform's different rounding (FMA) stays ~1e-15; 1e-12
      // is an empirical margin (2026-12-13, x86-64 GCC 12).
      CHECK_THAT(got[i][j], WithinRel(want[i][j], 1e-12) || WithinAbs(want[i][j], 1e-12));
    }
  }
}

TEST_CASE("golden: Henon spectrum within its statistical error", "[unit]") {
  const auto r = run_tapdyn("lyapunov --system henon --iterations 2e4 -o -");
  REQUIRE(r.status == 0);
  const auto want = tapdyn::read_table_rows(golden("lyapunov_henon.tsv"));
  REQUIRE(want.size() == 1);
  // Compare the printed table: a chaotic run can differ across platforms, but the exponents
  // must agree within 4·√2 standard errors (statistical; both runs have the same σ).
  for (int i = 0; i < 2; ++i) {
    const std::string key = "  " + std::to_string(i + 1) + "   ";
    const auto pos = r.out.find(key);
    REQUIRE(pos != std::string::npos);
    const double lambda = std::stod(r.out.substr(pos + key.size()));
    const double se = want[0][static_cast<std::size_t>(3 + i)];  // columns: ic, lambda_1..2, stderr_1..2
    CHECK(std::abs(lambda - want[0][static_cast<std::size_t>(1 + i)]) <= 4 * std::sqrt(2.0) * se);
  }
}

TEST_CASE("golden: three-vortex collapse with Gauss-Legendre s = 3", "[unit]") {
  TempDir d("golden_ham");
  const std::string f = d.file("h.tsv");
  const auto r = run_tapdyn("hamiltonian --system vortices --scheme gauss6 --config collapse --dt 1e-2 --steps 100 "
                            "--record-every 20 -o '" + f + "'");
  REQUIRE(r.status == 0);
  const auto got = tapdyn::read_table_rows(f), want = tapdyn::read_table_rows(golden("hamiltonian_collapse.tsv"));
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    REQUIRE(got[i].size() == want[i].size());
    for (std::size_t j = 0; j < got[i].size(); ++j) {
      // A regular (non-chaotic) trajectory to t = 1 with the stage equations solved to round-off:
      // other rounding (FMA, libm) moves it by ~1e-15; 1e-12 is an empirical margin (2026-12-13).
      CHECK(got[i][j] == Approx(want[i][j]).epsilon(1e-12).margin(1e-12));
    }
  }
}
