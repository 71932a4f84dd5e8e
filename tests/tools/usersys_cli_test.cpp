// SPDX-License-Identifier: MIT
// --system-file / --system file:FILE (issue 17): a user equation file runs through the same
// subcommands as a catalogue name. Independent check: the built-in system of the same
// equations (data/systems/henon.toml is written in lib/maps/henon.hpp's operation order,
// so the rows must be byte-identical; the .ode Lorenz file's right-hand side is Lorenz's).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

namespace {
const std::string src = TAPDYN_SOURCE_DIR;
const std::string henon_file = src + "/data/systems/henon.toml";
const std::string lorenz_ode = src + "/tests/tools/data/xppaut_lorenz.ode";

/// Environment for one backend with a private cache (so a compile is not skipped by a
/// cache entry of another run and the user's cache is untouched).
std::string env(const TempDir& dir, const char* backend) {
  return std::string("TAPDYN_CACHE_DIR='") + dir.file("cache") + "' TAPDYN_USERSYS_BACKEND=" + backend + " ";
}

std::vector<std::vector<double>> numbers(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream l(line);
    std::vector<double> r;
    for (double v; l >> v;) r.push_back(v);
    rows.push_back(r);
  }
  return rows;
}

std::string header_value(const std::string& path, const std::string& key) {
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# " + key + " = ", 0) == 0) return line.substr(key.size() + 5);
  return "";
}
}  // namespace

TEST_CASE("system file (--system-file) henon.toml: orbit and sweep rows byte-identical to --system henon", "[unit]") {
  TempDir dir("usersys_cli");
  const std::string ref_orbit = dir.file("ref_orbit.dat"), ref_sweep = dir.file("ref_sweep.dat");
  REQUIRE(run_tapdyn("orbit --system henon --transient 100 --record 2000 -o '" + ref_orbit + "'").status == 0);
  REQUIRE(run_tapdyn("sweep --system henon --param a=1.0:1.4:41 --transient 200 --record 50 -o '" + ref_sweep + "'").status == 0);
  REQUIRE(!data_lines(ref_orbit).empty());
  REQUIRE(!data_lines(ref_sweep).empty());
  for (const char* backend : {"compiled", "interpreted"}) {
    CAPTURE(backend);
    const std::string o1 = dir.file(std::string("o1_") + backend), o2 = dir.file(std::string("o2_") + backend),
                      s1 = dir.file(std::string("s1_") + backend);
    // run_tapdyn prefixes the executable, so the environment goes through env(1).
    const auto e1 = std::system(("env " + env(dir, backend) + "'" + std::string(TAPDYN_EXE) + "' orbit --system-file '" +
                                 henon_file + "' --transient 100 --record 2000 -o '" + o1 + "' 2>/dev/null")
                                    .c_str());
    REQUIRE(e1 == 0);
    CHECK(data_lines(o1) == data_lines(ref_orbit));
    const auto e2 = std::system(("env " + env(dir, backend) + "'" + std::string(TAPDYN_EXE) + "' orbit --system 'file:" +
                                 henon_file + "' --transient 100 --record 2000 -o '" + o2 + "' 2>/dev/null")
                                    .c_str());
    REQUIRE(e2 == 0);
    CHECK(data_lines(o2) == data_lines(ref_orbit));
    const auto e3 = std::system(("env " + env(dir, backend) + "'" + std::string(TAPDYN_EXE) + "' sweep --system-file '" +
                                 henon_file + "' --param a=1.0:1.4:41 --transient 200 --record 50 -o '" + s1 + "' 2>/dev/null")
                                    .c_str());
    REQUIRE(e3 == 0);
    CHECK(data_lines(s1) == data_lines(ref_sweep));
    // Provenance: the file and the hash of its bytes reproduce the run.
    const std::string file_line = header_value(o1, "system_file");
    CHECK(file_line.find(henon_file) != std::string::npos);
    CHECK(file_line.find("FNV-1a-64 ") != std::string::npos);
  }
}

TEST_CASE("system file (--system-file) of XPPAUT's Lorenz .ode: poincare crossings agree with --system lorenz", "[unit]") {
  TempDir dir("usersys_cli_ode");
  const std::string ref = dir.file("ref.dat"), user = dir.file("user.dat");
  const std::string args = " --plane z=27 --crossings 200 --transient 5 -o ";
  REQUIRE(run_tapdyn("poincare --system lorenz" + args + "'" + ref + "'").status == 0);
  const auto rc = std::system(("env " + env(dir, "compiled") + "'" + std::string(TAPDYN_EXE) + "' poincare --system-file '" +
                               lorenz_ode + "'" + args + "'" + user + "' 2>/dev/null")
                                  .c_str());
  REQUIRE(rc == 0);
  const auto a = numbers(slurp(ref)), b = numbers(slurp(user));
  REQUIRE(a.size() == 200);
  REQUIRE(b.size() == a.size());
  // 1e-12: the same equations, the same stepper and section search; only the rounding of the
  // right-hand side's evaluation order may differ (both write sigma*(y-x) etc. the same way, so
  // in practice the crossings are identical). Chaos amplifies a 1-ulp difference by about
  // e^(0.9 t) over the run, so 200 crossings (t ~ 150) would not stay within 1e-12 if the
  // evaluations differed at all: this checks that they do not.
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(b[i].size() == a[i].size());
    for (std::size_t j = 0; j < a[i].size(); ++j) worst = std::max(worst, std::abs(a[i][j] - b[i][j]));
  }
  CAPTURE(worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("system file (--system-file): a bad file is one line with file:line:column, exit 2, no output", "[unit]") {
  TempDir dir("usersys_cli_bad");
  const std::string bad = dir.file("bad.toml"), out = dir.file("out.dat");
  {
    std::ofstream f(bad);
    f << "name = \"bad\"\nkind = \"map\"\nequations = '''\nx' = 1.0 - a*x*x + y +\n'''\n"
         "[[variable]]\nname = \"x\"\ninitial = 0.1\n[[parameter]]\nname = \"a\"\ndefault = 1.4\n";
  }
  for (const char* sub : {"orbit", "sweep --param a=1:1.4:3"}) {
    CAPTURE(sub);
    const auto r = run_tapdyn(std::string(sub) + " --system-file '" + bad + "' -o '" + out + "'");
    CHECK(r.status == 2);
    CHECK(r.err_lines() == 1);
    CHECK(r.err.find(bad + ":") != std::string::npos);
    CHECK(!fs::exists(out));
  }
  const auto missing = run_tapdyn("orbit --system-file '" + dir.file("nosuch.toml") + "' -o '" + out + "'");
  CHECK(missing.status == 2);
  CHECK(missing.err_lines() == 1);
  CHECK(!fs::exists(out));
  const auto both = run_tapdyn("orbit --system henon --system-file '" + henon_file + "' -o '" + out + "'");
  CHECK(both.status == 2);
  CHECK(!fs::exists(out));
}

TEST_CASE("systems --system-file and systems file:FILE describe the file's system", "[unit]") {
  TempDir dir("usersys_cli_sys");
  for (const std::string& how : {"--system-file '" + henon_file + "'", "'file:" + henon_file + "'"}) {
    CAPTURE(how);
    const auto r = run_tapdyn("systems " + how);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("henon-file") != std::string::npos);
    CHECK(r.out.find("variables: x [1] y [1]") != std::string::npos);  // units of each variable
    CHECK(r.out.find(henon_file) != std::string::npos);
  }
  // A forced user flow: the file's forcing period and its value, not the built-ins' "2 pi/omega".
  const auto d = run_tapdyn("systems --system-file '" + std::string(TAPDYN_SOURCE_DIR) + "/data/systems/duffing.toml'");
  REQUIRE(d.status == 0);
  CHECK(d.out.find("periodically forced: period 2*pi/omega (time units; 5.235987755982989 at the defaults)") !=
        std::string::npos);
}
