// SPDX-License-Identifier: MIT
// Issue 14 (hardening): memory and work estimates before a run, case files that state their kind
// and physics, no non-finite rows, the Lyapunov sum check, the Hamiltonian drift status, and
// messages that name what the user typed. Each case is one that used to crash, hang or pass
// silently (the reproducers).
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "support/run.hpp"

using tapdyn::testing::run_tapdyn;
using tapdyn::testing::TempDir;
namespace fs = std::filesystem;

namespace {
std::string fig(const char* name) { return std::string("'") + TAPDYN_SOURCE_DIR + "/data/cases/" + name + "'"; }

/// One line on stderr containing every `part`, exit `status`, and nothing left in `dir`.
void expect_refusal(const std::string& args, int status, std::initializer_list<const char*> parts, const TempDir& dir) {
  const auto r = run_tapdyn(args);
  CAPTURE(args, r.err);
  CHECK(r.status == status);
  CHECK(r.err_lines() == 1);
  for (const char* p : parts) CHECK(r.err.find(p) != std::string::npos);
  CHECK(fs::is_empty(dir.path));
}
}  // namespace

TEST_CASE("huge counts are refused before the run by the memory estimate, naming the flag or key", "[unit]") {
  TempDir d("harden_mem");
  const std::string out = " -o '" + d.file("x.dat") + "'";
  const std::string dir = " -o '" + d.file("run") + "'";
  // Each of these aborted with std::bad_alloc or std::length_error (exit 134) and left FILE.tmp.<pid>.
  expect_refusal("orbit --system henon --record 9e15" + out, 2, {"--record = 9000000000000000", "memory", "limit"}, d);
  expect_refusal("sweep --system logistic --param r=2:3:2 --record 1e14" + out, 2, {"--record = 100000000000000", "memory"}, d);
  expect_refusal("dimension --system henon --points 9e15" + out, 2, {"--points = 9000000000000000", "memory"}, d);
  expect_refusal("bsr --case " + fig("fig4.toml") + " --height 1e15" + dir, 2, {"--height = 1e+15", "memory"}, d);
  for (const char* sub : {"dem", "bsr", "compare"}) {
    expect_refusal(std::string(sub) + " --case " + fig("fig4.toml") + " --set n_spheres=1000000000" + dir, 2,
                   {"n_spheres = 1000000000", "memory"}, d);
    // 2^63 - 1 (a std::length_error before) is refused as --set's value already: no count
    // above 2^53 is an exact integer in the case's double-valued --set (core/spec.cpp).
    expect_refusal(std::string(sub) + " --case " + fig("fig4.toml") + " --set n_spheres=9223372036854775807" + dir, 2,
                   {"n_spheres = '9223372036854775807'", "integer"}, d);
  }
}

TEST_CASE("the flag --max-memory sets the limit of the estimate, with byte suffixes", "[unit]") {
  TempDir d("harden_maxmem");
  const std::string out = d.file("x.dat");
  // 1000 Hénon points need ~100 kB (orbit_memory): refused under 1K, run under 1G.
  expect_refusal("orbit --system henon --record 1000 --max-memory 1K -o '" + out + "'", 2,
                 {"--record = 1000", "the limit is 1 KiB (--max-memory)"}, d);
  expect_refusal("orbit --system henon --max-memory 12Q -o '" + out + "'", 2, {"--max-memory = '12Q'"}, d);
  const auto ok = run_tapdyn("orbit --system henon --record 1000 --max-memory 1G -o '" + out + "'");
  CAPTURE(ok.err);
  CHECK(ok.status == 0);
  CHECK(fs::exists(out));
}

TEST_CASE("bsr refuses a run longer than its step limit up front, naming the key", "[unit]") {
  TempDir d("harden_bsr_work");
  const std::string dir = " -o '" + d.file("run") + "'";
  // Both used to run on with no refusal (duration = 1e30: 1e31 tap events and steps).
  expect_refusal("bsr --case " + fig("fig4.toml") + " --set duration=1e30" + dir, 2, {"duration = 1e+30", "step limit"}, d);
  expect_refusal("bsr --case " + fig("fig4.toml") + " --set output_interval=1e-12" + dir, 2,
                 {"output_interval = 1e-12", "step limit"}, d);
}

TEST_CASE("a case file states its kind and its physics keys; a directory, an empty or a truncated file is refused",
          "[unit]") {
  TempDir d("harden_case");
  TempDir o("harden_case_out");
  const std::string dir = " -o '" + o.file("run") + "'";
  const std::string empty = d.file("empty.toml"), truncated = d.file("truncated.toml");
  std::ofstream(empty).flush();
  // fig4.toml cut after its restitution: no floor, no amplitude (it used to run the defaults).
  std::ofstream(truncated) << "kind = \"dem\"\nn_spheres = 10\ndiameter = 0.2\ndensity = 2.5\nrestitution = 0.98\n";
  for (const char* sub : {"dem", "bsr"}) {
    expect_refusal(std::string(sub) + " --case '" + empty + "'" + dir, 2, {"no 'kind' key", "empty.toml"}, o);
    expect_refusal(std::string(sub) + " --case '" + d.path.string() + "'" + dir, 2, {"is a directory"}, o);
    expect_refusal(std::string(sub) + " --case '" + truncated + "'" + dir, 2, {"no 'floor' key", "truncated.toml"}, o);
  }
  expect_refusal("hamiltonian --case '" + empty + "' -o '" + o.file("h.tsv") + "'", 2, {"no 'kind' key"}, o);
  expect_refusal("hamiltonian --case " + fig("fig4.toml") + " -o '" + o.file("h.tsv") + "'", 2, {"must be \"hamiltonian\""}, o);
  expect_refusal("hamiltonian --case '" + d.path.string() + "' -o '" + o.file("h.tsv") + "'", 2, {"is a directory"}, o);
}

TEST_CASE("inputs that made non-finite rows are refused up front", "[unit]") {
  TempDir d("harden_nonfinite");
  // Used to write "0 nan ... inf" and 29 rows with r = inf.
  expect_refusal("hamiltonian --system bec --steps 10 --radius 1e308 -o '" + d.file("b.tsv") + "'", 2,
                 {"--radius = 1e+308", "1e150"}, d);
  expect_refusal("dimension --system henon --points 500 --r-min-fraction 1e-320 -o '" + d.file("c.dat") + "'", 2,
                 {"--r-min-fraction", "1e-300"}, d);
}

TEST_CASE("lyapunov: a sum of exponents that misses <div f> is a status, not a number", "[unit]") {
  // --interval 5 holds a growth e^(14.6 * 5) between the first and last tangent vectors, beyond
  // double precision: the spectrum summed to -1.97 against div f = -13.67, exit 0.
  const auto bad = run_tapdyn("lyapunov --system lorenz --time 100 --interval 5");
  CAPTURE(bad.out, bad.err);
  CHECK(bad.status == 1);
  CHECK(bad.out.find("tangent frame collapsed") != std::string::npos);
  const auto good = run_tapdyn("lyapunov --system lorenz --time 100");
  CAPTURE(good.out, good.err);
  CHECK(good.status == 0);
}

TEST_CASE("hamiltonian reports its invariant drift as a status", "[unit]") {
  TempDir d("harden_drift");
  const std::string out = d.file("rk4.tsv");
  // RK4 (not structure-preserving) through Aref's collapse at tau = 2.12: H went from -0.28768 to
  // -0.56510 (measured with the release before this check, dt = 1e-3) and the run exited 0.
  const auto r = run_tapdyn("hamiltonian --case " + fig("vortex_collapse.toml") + " --scheme rk4 --steps 3000 -o '" + out + "'");
  CAPTURE(r.err);
  CHECK(r.status == 1);
  CHECK(r.err.find("invariant_drift: H drifted") != std::string::npos);
  CHECK(tapdyn::testing::slurp(out).find("# invariant drift = H drifted") != std::string::npos);
  // The case as given (gauss6 to 0.9 tau) stays within the default --max-drift.
  const auto ok = run_tapdyn("hamiltonian --case " + fig("vortex_collapse.toml") + " -o '" + out + "'");
  CAPTURE(ok.err);
  CHECK(ok.status == 0);
}

TEST_CASE("messages name the flag or key the user typed, not a struct field", "[unit]") {
  TempDir d("harden_msg");
  const std::string out = " -o '" + d.file("x.dat") + "'";
  const std::string dir = " -o '" + d.file("run") + "'";
  expect_refusal("orbit --system henon --record 0" + out, 2, {"--record = 0"}, d);
  expect_refusal("bsr --case " + fig("fig4.toml") + " --cells-per-radius 0" + dir, 2, {"--cells-per-radius"}, d);
  expect_refusal("sweep --system logistic --param r=2:3:2 --orbits ''" + out, 2, {"(after '--orbits')", "is empty"}, d);
  expect_refusal("scan2d --system henon --param a=1:1.2:2 --param2 b=0.2:0.3:2 --status ''" + out, 2,
                 {"(after '--status')", "is empty"}, d);
  for (const auto& r : {run_tapdyn("orbit --system henon --record 0" + out),
                        run_tapdyn("bsr --case " + fig("fig4.toml") + " --m0 1e-300" + dir),
                        run_tapdyn("dem --case " + fig("fig4.toml") + " --set density=1e308" + dir)}) {
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("Options::") == std::string::npos);
    CHECK(r.err.find("Params::") == std::string::npos);
    CHECK(r.err.find("advance") == std::string::npos);
    CHECK(r.err.find("dt = inf") == std::string::npos);
  }
  if (::geteuid() != 0) {  // root writes anywhere
    const std::string ro = d.file("ro");
    fs::create_directory(ro);
    ::chmod(ro.c_str(), 0555);
    const auto r = run_tapdyn("dem --case " + fig("fig4.toml") + " -o '" + ro + "/run'");
    CHECK(r.status == 2);
    CHECK(r.err.find(".tapdyn-probe") == std::string::npos);
    ::chmod(ro.c_str(), 0755);
  }
}
