// SPDX-License-Identifier: MIT
// `tapdyn dem` as a user meets it: help, a small run writing its files, and bad input.
#include <filesystem>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

namespace {
std::string fig(const char* name) { return std::string("'") + TAPDYN_SOURCE_DIR + "/data/cases/" + name + "'"; }
}  // namespace

TEST_CASE("tapdyn dem --help exits 0 and shows an example", "[unit]") {
  const auto r = run_tapdyn("dem --help");
  CHECK(r.status == 0);
  CHECK(r.out.find("--case") != std::string::npos);
  CHECK(r.out.find("Example") != std::string::npos);
}

TEST_CASE("tapdyn dem writes its four files into a new directory with a summary", "[unit]") {
  TempDir d("dem_cli");
  const std::string out = d.file("run/sub");
  const auto r = run_tapdyn("dem --case " + fig("fig4.toml") + " --set duration=0.06 --set n_spheres=3 -o '" + out + "'");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("time step: dt = ") != std::string::npos);
  CHECK(r.out.find("status: ok") != std::string::npos);
  for (const char* f : {"trajectories.dat", "com.dat", "energy.dat", "taps.dat"}) {
    CAPTURE(f);
    REQUIRE(fs::exists(fs::path(out) / f));
    const auto t = tapdyn::read_table_text((fs::path(out) / f).string());
    CHECK(t.header.front().find("tapdyn") != std::string::npos);
  }
  const auto traj = tapdyn::read_table_rows((fs::path(out) / "trajectories.dat").string());
  REQUIRE(traj.size() > 100);
  CHECK(traj.front().size() == 7);  // t, y_1..3, v_1..3
  const auto taps = tapdyn::read_table_rows((fs::path(out) / "taps.dat").string());
  CHECK(taps.size() == 1);
}

TEST_CASE("tapdyn dem bad input: one line, exit 2, nothing written", "[unit]") {
  TempDir d("dem_cli_bad");
  const std::string out = d.file("never");
  const std::string o = " -o '" + out + "'";
  const char* bad[] = {
      "--set diameter=-0.2",   "--set diameter=0",        "--set density=0",   "--set k1=0",
      "--set restitution=1.5", "--set tap_duration=0",    "--set tap_start=-1", "--set initial_gap=-0.1",
      "--set diamter=0.2",     "--case /nonexistent.toml", "--bogus",
      // Issue 14: these overflowed the step count and ran "0 steps ... status ok".
      "--set duration=1e13",   "--set k1=1e308",
  };
  for (const char* args : bad) {
    CAPTURE(args);
    const auto r = run_tapdyn(std::string("dem ") + args + o);
    CHECK(r.status == 2);
    CHECK(r.err_lines() == 1);
    CHECK(r.out.empty());
    CHECK_FALSE(fs::exists(out));
  }
  const auto r = run_tapdyn("dem --set diamter=0.2" + o);
  CHECK(r.err.find("valid keys") != std::string::npos);
}
