// SPDX-License-Identifier: MIT
// tapdyn bsr and tapdyn compare from the command line: a smoke run, and bad input (exit 2, one
// line naming the problem, no output directory left behind).
#include <filesystem>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

namespace {
const std::string fig4 = std::string(" --case '") + TAPDYN_SOURCE_DIR + "/data/cases/fig4.toml'";
// Three spheres, 0.02 s, a coarse grid: a smoke run of a second or so.
const std::string small = fig4 + " --set n_spheres=3 --set duration=0.02";
const std::string tiny = small + " --cells-per-radius 2 --height 2";
}  // namespace

TEST_CASE("tapdyn compare and tapdyn bsr run a tiny case and write their files", "[unit]") {
  TempDir d("bsr_cli_ok");
  const auto c = run_tapdyn("compare" + tiny + " -o '" + d.file("cmp") + "'");
  INFO(c.err);
  CHECK(c.status == 0);
  CHECK(c.out.find("max S / d") != std::string::npos);
  for (const char* f : {"separation.dat", "ke.dat", "summary.dat", "dem_trajectories.dat", "bsr_markers.dat"})
    CHECK(fs::exists(d.path / "cmp" / f));
  const auto b = run_tapdyn("bsr" + tiny + " -o '" + d.file("bsr") + "'");
  INFO(b.err);
  CHECK(b.status == 0);
  for (const char* f : {"markers.dat", "energy.dat", "fields.dat"}) CHECK(fs::exists(d.path / "bsr" / f));
  // The mass-coordinate scheme (both closures): markers, energy and the per-tap events.
  for (const char* closure : {"contact", "kernel"}) {
    const std::string dir = d.file(std::string("lag_") + closure);
    const auto l = run_tapdyn("bsr" + small + " --scheme lagrangian --cells-per-sphere 2 --closure " + closure + " -o '" +
                              dir + "'");
    INFO(l.err);
    CHECK(l.status == 0);
    CHECK(l.out.find(std::string(closure) + " closure") != std::string::npos);
    for (const char* f : {"markers.dat", "energy.dat", "events.dat"}) CHECK(fs::exists(fs::path(dir) / f));
  }
  const auto lc = run_tapdyn("compare" + small + " --scheme lagrangian --cells-per-sphere 2 -o '" + d.file("lcmp") + "'");
  INFO(lc.err);
  CHECK(lc.status == 0);
  CHECK(lc.out.find("m0 derived (no fit)") != std::string::npos);
}

TEST_CASE("tapdyn compare and tapdyn bsr: bad input is one line, exit 2, nothing written", "[unit]") {
  TempDir d("bsr_cli_bad");
  const std::vector<BadInput> cases = {
      {" --cells-per-radius 0", "--cells-per-radius = 0"},
      {" --cells-per-radius -3", "--cells-per-radius = -3"},
      {" --courant 2", "courant = 2"},
      {" --courant 0", "courant = 0"},
      {" --set initial_gap=0.01", "initial_gap"},
      {" --m0 -1", "m0 = -1"},
      {" --height nan", "height = nan"},  // was silently replaced by the default
      {" --height -1", "height = -1"},
      {" --scheme upwind", "--scheme = 'upwind'"},
      {" --scheme lagrangian --closure soft", "--closure = 'soft'"},
      {" --scheme lagrangian --cells-per-sphere 0", "cells_per_sphere = 0"},
  };
  for (const std::string sub : {"compare", "bsr"}) check_refused(cases, d.file(sub + "_out"), sub + small);
  const auto f = run_tapdyn("compare" + tiny + " --fit-m0 --fit-low 2 -o '" + d.file("fit") + "'");
  CHECK(f.status == 2);
  CHECK(f.err_lines() == 1);
  CHECK(f.err.find("fit bracket") != std::string::npos);
  for (const auto& e : fs::directory_iterator(d.path)) FAIL("stray file " << e.path());
}

TEST_CASE("tapdyn compare: a DEM that fails numerically is exit 1 with its status, nothing written", "[unit]") {
  TempDir d("bsr_cli_demfail");
  // A fixed DEM step of 3e-4 s breaks the 1% overlap limit at the first contact.
  const auto r = run_tapdyn("compare" + tiny + " --set dt=3e-4 -o '" + d.file("out") + "'");
  CAPTURE(r.err);
  CHECK(r.status == 1);
  CHECK(r.err.find("overlap limit exceeded") != std::string::npos);
  CHECK_FALSE(fs::exists(d.file("out")));
}
