// SPDX-License-Identifier: MIT
// Issue 14: the files of a `dem` or `compare` run in one directory are one set. An earlier run's
// file that this run does not write is removed, and a run that fails on its last file (a full
// disk, simulated by a file-size limit) exits 2 and leaves the previous set exactly as it was.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "support/run.hpp"

using tapdyn::testing::run_tapdyn;
using tapdyn::testing::slurp;
using tapdyn::testing::TempDir;
namespace fs = std::filesystem;

namespace {
// Three spheres for 0.05 s: a DEM run of well under a second.
const std::string short_dem = " --set n_spheres=3 --set duration=0.05 --set tap_start=0";
const std::string tiny_compare = std::string(" --case '") + TAPDYN_SOURCE_DIR +
                                 "/data/cases/fig4.toml' --set n_spheres=3 --set duration=0.2 --cells-per-radius 2 --height 2";

/// Runs tapdyn and requires exit 0.
void run_ok(const std::string& args) {
  const auto r = run_tapdyn(args);
  INFO(r.err);
  REQUIRE(r.status == 0);
}

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) m[e.path().filename().string()] = slurp(e.path().string());
  return m;
}
}  // namespace

TEST_CASE("dem --set write_trajectories=false removes the trajectories.dat of an earlier dem run", "[unit]") {
  TempDir d("set_stale");
  const std::string out = d.file("run");
  run_ok("dem" + short_dem + " -o '" + out + "'");
  REQUIRE(fs::exists(d.path / "run" / "trajectories.dat"));
  fs::path mine = d.path / "run" / "notes.txt";  // not a dem file: never touched
  { std::ofstream(mine) << "mine\n"; }
  run_ok("dem" + short_dem + " --set write_trajectories=false -o '" + out + "'");
  CHECK_FALSE(fs::exists(d.path / "run" / "trajectories.dat"));
  for (const char* f : {"com.dat", "energy.dat", "taps.dat"})
    CHECK(slurp((d.path / "run" / f).string()).find("write_trajectories = false") != std::string::npos);
  CHECK(slurp(mine.string()) == "mine\n");
  for (const auto& e : fs::directory_iterator(d.path / "run"))
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("compare into a full disk exits 2 and leaves the previous set of files as it was", "[unit]") {
  TempDir d("set_full");
  const std::string out = d.file("cmp");
  run_ok("compare" + tiny_compare + " -o '" + out + "'");
  const auto before = contents(d.path / "cmp");
  REQUIRE(before.count("separation.dat") == 1);
  REQUIRE(before.count("summary.dat") == 1);
  // A limit the first file written (separation.dat) fits under but a later one does not: without
  // the set, separation.dat was replaced and the rest left stale (the issue-14 report). Sizes
  // measured here, so the test does not depend on the header's length.
  const auto small = before.at("separation.dat").size();
  std::size_t big = 0;
  for (const auto& [name, text] : before) big = std::max(big, text.size());
  const auto blocks = small / 1024 + 1;  // ulimit -f counts 1024-byte blocks
  REQUIRE(blocks * 1024 < big);
  // SIGXFSZ ignored (inherited through exec): the write fails with EFBIG, as ENOSPC would.
  const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec '" + TAPDYN_EXE + "' compare" +
                          tiny_compare + " --courant 0.4 -o '" + out + "'\" >/dev/null 2>'" + d.file("err") + "'";
  const int rc = std::system(cmd.c_str());
  const std::string err = slurp(d.file("err"));
  fs::remove(d.file("err"));
  INFO(err);
  CHECK((WIFEXITED(rc) ? WEXITSTATUS(rc) : -1) == 2);
  CHECK(err.find("tapdyn compare: error: cannot finish output file") != std::string::npos);  // not a bad-input exit
  CHECK(contents(d.path / "cmp") == before);  // every file as before, and no temporary
}
