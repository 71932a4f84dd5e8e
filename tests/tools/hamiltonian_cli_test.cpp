// SPDX-License-Identifier: MIT
// tapdyn hamiltonian and tapdyn invariants as a user meets them.
#include <cmath>
#include <complex>
#include <filesystem>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

TEST_CASE("hamiltonian and invariants have --help, exiting 0", "[unit]") {
  for (const char* sub : {"hamiltonian", "invariants"}) {
    CAPTURE(sub);
    const auto r = run_tapdyn(std::string(sub) + " --help");
    CHECK(r.status == 0);
    CHECK(r.out.find("--scheme") != std::string::npos);
    CHECK(r.out.find("Example") != std::string::npos);
  }
}

TEST_CASE("hamiltonian: bad input is one line, exit 2, no file", "[unit]") {
  TempDir d("ham_bad");
  const std::string out = d.file("out.tsv");
  const std::string bad_case = d.file("bad.toml");
  {
    std::ofstream f(bad_case);
    f << "kind = \"hamiltonian\"\nsystem = \"vortices\"\ngamma = [1.0, 1.0]\nx = [0.0, 0.0]\ny = [1.0, 1.0]\n";
  }
  check_refused({
      {"hamiltonian --system fluid", "unknown system 'fluid'"},
      {"hamiltonian --scheme verlet", "unknown scheme 'verlet' for system vortices"},
      {"hamiltonian --system magnets --scheme pair", "unknown scheme 'pair' for system magnets"},
      {"hamiltonian --dt 0", "dt = 0"},
      {"hamiltonian --steps 0", "steps = 0"},
      {"hamiltonian --config ngon:0", "ngon:0"},
      {"hamiltonian --config hexagon", "known: ngon:N, random:N, collapse"},
      {"hamiltonian --case " + bad_case, "vortices 0 and 1 coincide"},
      {"hamiltonian --case " + d.file("missing.toml"), "missing.toml"},
      {"hamiltonian --system magnets --space-dimension 4", "--space-dimension = 4; must be 1, 2 or 3"},
      {"hamiltonian --system bec --radius -1", "radius = -1"},
      {"invariants --tolerance 0", "tolerance = 0"},
      {"hamiltonian --bogus", "bogus"},
  }, out);
}

TEST_CASE("hamiltonian writes the trajectory with provenance and invariants", "[unit]") {
  TempDir d("ham_run");
  const std::string out = d.file("run.tsv");
  const auto r = run_tapdyn("hamiltonian --system vortices --scheme pair-yoshida4 --config collapse --dt 1e-3 --steps 200 "
                            "--record-every 50 -o '" + out + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto t = tapdyn::read_table_text(out);
  REQUIRE(t.columns.size() == 11);
  CHECK(t.columns[1] == "H");
  CHECK(t.columns[4] == "I");
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 5);
  CHECK_THAT(rows.back()[0], Catch::Matchers::WithinAbs(0.2, 1e-15));
  // The pair splitting conserves the angular impulse to round-off (I = 1 here).
  CHECK_THAT(rows.back()[4], Catch::Matchers::WithinAbs(1.0, 1e-13));
  bool has_scheme = false;
  for (const auto& h : t.header) has_scheme = has_scheme || h.find("scheme = pair-yoshida4") != std::string::npos;
  CHECK(has_scheme);
}

TEST_CASE("invariants prints PASS or FAIL and exits 1 on FAIL", "[unit]") {
  TempDir d("ham_inv");
  const std::string out = d.file("inv.tsv");
  const std::string base = "invariants --system vortices --config random:4 --seed 3 --dt 1e-3 --steps 100 ";
  const auto pass = run_tapdyn(base + "--scheme gauss6 --tolerance 1e-6 -o '" + out + "'");
  CAPTURE(pass.out, pass.err);
  CHECK(pass.status == 0);
  CHECK(pass.out.find("PASS") != std::string::npos);
  CHECK(pass.out.find("max |dH/H| over [0, 10T]") != std::string::npos);
  CHECK(tapdyn::read_table_rows(out).size() == 1001);
  const auto fail = run_tapdyn("invariants --system vortices --config random:4 --seed 3 --dt 0.05 --steps 100 --scheme rk4 --tolerance 1e-14");
  CHECK(fail.status == 1);
  CHECK(fail.out.find("FAIL") != std::string::npos);
}

TEST_CASE("the collapse case file reproduces Aref's closed form", "[unit]") {
  TempDir d("ham_case");
  const std::string out = d.file("collapse.tsv");
  const auto r = run_tapdyn("hamiltonian --case '" + std::string(TAPDYN_SOURCE_DIR) +
                            "/data/cases/vortex_collapse.toml' --record-every 1909 -o '" + out + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 2);
  const auto& last = rows.back();
  const double t = last[0];
  CHECK_THAT(t, Catch::Matchers::WithinAbs(1.909, 1e-12));
  // Closed form z_k(t) = Z + (z_k(0) − Z)(1 − t/τ)^{−λτ}; λ from ż_k(0) = λ(z_k(0) − Z), which for
  // this triple is the same for every vortex: vortex 1 gives it.
  using C = std::complex<double>;
  const C z0[3] = {C(-1, 0), C(1, 0), C(1, std::sqrt(2.0))};
  const double g[3] = {2, 2, -1};
  const C centre = (2.0 * z0[0] + 2.0 * z0[1] - z0[2]) / 3.0;
  C v0 = 0;
  for (int j = 1; j < 3; ++j) v0 += C(0, 1) * g[j] / std::conj(z0[0] - z0[j]);
  const C lambda = v0 / (z0[0] - centre);
  const double tau = -1.0 / (2.0 * lambda.real());
  const C f = std::exp(-lambda * tau * std::log(1.0 - t / tau));
  for (int k = 0; k < 3; ++k) {
    const C zk = centre + (z0[k] - centre) * f;
    CAPTURE(k);
    // gauss6 at dt = 1e-3 to 0.9τ: measured error 3.6e-15 (2026-12-13, GCC 12 x86-64), i.e. at
    // round-off; bound 1e-12 (empirical, leaves room for other platforms' rounding).
    CHECK_THAT(last[5 + 2 * k], Catch::Matchers::WithinAbs(zk.real(), 1e-12));
    CHECK_THAT(last[6 + 2 * k], Catch::Matchers::WithinAbs(zk.imag(), 1e-12));
  }
}

TEST_CASE("random:N is reproducible from its seed; the BEC case passes its invariant check", "[unit]") {
  TempDir d("ham_seed");
  const std::string a = d.file("a.tsv"), b = d.file("b.tsv"), c = d.file("c.tsv");
  const std::string args = "hamiltonian --config random:6 --scheme pair --dt 1e-3 --steps 10 --record-every 10 ";
  REQUIRE(run_tapdyn(args + "--seed 5 -o '" + a + "'").status == 0);
  REQUIRE(run_tapdyn(args + "--seed 5 -o '" + b + "'").status == 0);
  REQUIRE(run_tapdyn(args + "--seed 6 -o '" + c + "'").status == 0);
  CHECK(tapdyn::read_table_rows(a) == tapdyn::read_table_rows(b));
  CHECK(tapdyn::read_table_rows(a) != tapdyn::read_table_rows(c));
  const auto r = run_tapdyn("invariants --case '" + std::string(TAPDYN_SOURCE_DIR) +
                            "/data/cases/bec_vortex_dipole.toml' --steps 200 --tolerance 1e-8");
  CAPTURE(r.out, r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find("PASS") != std::string::npos);
  CHECK(r.out.find("linear impulse") == std::string::npos);  // not conserved in the trap: not checked
}

TEST_CASE("hamiltonian with --plot draws the trajectory picture", "[unit]") {
  if (!tapdyn::gnuplot_available()) return;  // the picture needs gnuplot; its absence is tested in cli_test
  TempDir d("ham_plot");
  const std::string out = d.file("run.tsv"), png = d.file("run.png");
  const auto r = run_tapdyn("hamiltonian --config ngon:5 --dt 1e-2 --steps 100 -o '" + out + "' --plot '" + png + "'");
  CAPTURE(r.err);
  CHECK(r.status == 0);
  CHECK(fs::exists(png));
  CHECK(fs::file_size(png) > 1000);
}

TEST_CASE("a failing run exits 1, names the step and writes no NaN", "[unit]") {
  TempDir d("ham_fail");
  const std::string out = d.file("run.tsv"), pair = d.file("pair.toml");
  {
    std::ofstream f(pair);
    f << "kind = \"hamiltonian\"\nsystem = \"vortices\"\ngamma = [1.0, 1.0]\nx = [0.0, 0.01]\ny = [0.0, 0.0]\n";
  }
  // Rotation rate 2/0.01² = 2e4: a Gauss step of dt = 1 cannot contract.
  const auto r = run_tapdyn("hamiltonian --case '" + pair + "' --scheme gauss4 --dt 1 --steps 3 -o '" + out + "'");
  CAPTURE(r.err);
  CHECK(r.status == 1);
  CHECK(r.err.find("not_converged") != std::string::npos);
  CHECK(r.err.find("step 1") != std::string::npos);
  const auto text = tapdyn::testing::slurp(out);
  CHECK(text.find("nan") == std::string::npos);
  CHECK(tapdyn::read_table_rows(out).size() == 1);  // only t = 0: the steps before the failure
}

TEST_CASE("hamiltonian: a flag given at its default value wins over the case file", "[unit]") {
  // Issue 12: the merge compared flags with their defaults, so `--omega0 1` lost to the file's 0.5.
  TempDir d("ham_merge");
  const std::string out = d.file("run.tsv");
  const std::string bec = std::string(TAPDYN_SOURCE_DIR) + "/data/cases/bec_vortex_dipole.toml";
  auto header_has = [&](const std::string& line) {
    const auto t = tapdyn::read_table_text(out);
    for (const auto& h : t.header)
      if (h.find(line) != std::string::npos) return true;
    return false;
  };
  auto r = run_tapdyn("hamiltonian --case '" + bec + "' --omega0 1 --steps 5 -o '" + out + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(header_has("omega0 = 1"));
  CHECK(header_has("steps = 5"));
  CHECK(header_has("scheme = pair-yoshida4"));  // not given: from the file
  r = run_tapdyn("hamiltonian --case '" + bec + "' --steps 5 -o '" + out + "'");
  REQUIRE(r.status == 0);
  CHECK(header_has("omega0 = 0.5"));
}

TEST_CASE("hamiltonian --help lists every registered scheme with its order", "[unit]") {
  const auto r = run_tapdyn("hamiltonian --help");
  REQUIRE(r.status == 0);
  for (const char* line : {"gauss4            4 SR-", "rk4               4 ---", "dopri5            5 --A",
                           "verlet-kahan-li8  8 SR-  magnets", "pair-kahan-li8    8 SR-  vortices,bec"})
    CHECK(r.out.find(line) != std::string::npos);
}
