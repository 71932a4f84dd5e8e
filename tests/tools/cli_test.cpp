// SPDX-License-Identifier: MIT
// The command line as a user meets it: help, exit codes, one-line errors, no stray files.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "support/run.hpp"
#include "tapdyn/core/table.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

TEST_CASE("every subcommand has --help, exiting 0", "[unit]") {
  CHECK(run_tapdyn("--help").status == 0);
  for (const char* sub : {"systems", "orbit", "sweep", "lyapunov", "scan2d", "merge"}) {
    CAPTURE(sub);
    const auto r = run_tapdyn(std::string(sub) + " --help");
    CHECK(r.status == 0);
    CHECK(r.out.find("--") != std::string::npos);
  }
  const auto s = run_tapdyn("sweep --help");
  CHECK(s.out.find("--transient") != std::string::npos);
  CHECK(s.out.find("Example") != std::string::npos);
}

TEST_CASE("bad input: one line on stderr, exit 2, no output file", "[unit]") {
  TempDir d("cli_bad");
  const std::string out = d.file("out.dat");
  check_refused({
      {"sweep --system com-map --param gamma=0:1:10 --bogus", "bogus"},
      {"sweep --system nosuch --param gamma=0:1:10", "unknown system 'nosuch'"},
      {"sweep --system com-map --param gamma=0:1:10 --set zeta=1", "unknown parameter 'zeta'"},
      {"sweep --system com-map --param gamma=0:1:10 --set rho=1.5", "rho = 1.5"},
      {"sweep --system com-map --param gamma=0:1:10 --set rho=0", "rho = 0"},
      {"sweep --system com-map --param gamma=0:1:10 --record 0", "record = 0"},
      {"sweep --system com-map --param gamma=0:1:0", "COUNT = 0"},
      {"sweep --system com-map --param gamma=5:1:10", "FROM must be <= TO"},
      {"sweep --system com-map --param gamma=0:1:10 --set rho=nan", "finite"},
      {"sweep --system com-map --param gamma=0:inf:10", "finite"},
      {"sweep --system com-map --param gamma=0:1:10 --transient -5", "transient = -5"},
      {"sweep --system com-map --param gamma=0:1:10 --ic 1,2,3", "needs 2"},
      {"sweep --system com-map --param gamma=0:1:10 --threads -1", "threads"},
      {"sweep --system com-map --param gamma=0:1:10 --threads 1e9", "--threads = 1e9; must be in [0, 1024]"},
      {"sweep --system com-mapp --param gamma=0:1:10", "did you mean 'com-map'"},
      {"sweeep --system com-map --param gamma=0:1:10", "unknown subcommand 'sweeep' (did you mean 'sweep'?)"},
      {"lyapunov --system henon --iterations 0", "iterations = 0"},
      {"lyapunov --system henon --exponents 3", "exponents = 3"},
      {"scan2d --system henon --param a=0:1:3 --param2 b=0:1:0", "COUNT = 0"},
      {"orbit --system logistic --set r=5", "r = 5"},
      // fuzz_flags found CLI11 2.1.2 looping forever on an empty word followed by an option.
      {"orbit --system logistic '' --record 5", "argument 4 is empty (after 'logistic')"},
      {"sweep '' --crossings 3", "argument 2 is empty (after 'sweep')"},
  }, out);
  for (const auto& e : fs::directory_iterator(d.path)) FAIL("stray file " << e.path());
}

TEST_CASE("an unwritable output path is refused before any work", "[unit]") {
  for (const char* path : {"/nonexistent-dir/out.dat", "/proc/out.dat"}) {
    CAPTURE(path);
    const auto r = run_tapdyn(std::string("sweep --system logistic --param r=2:3:5 -o ") + path);
    CHECK(r.status == 2);
    CHECK(r.err_lines() == 1);
    CHECK(r.err.find(path) != std::string::npos);
  }
  const auto p = run_tapdyn("sweep --system logistic --param r=2:3:5 --plot x.png");
  CHECK(p.status == 2);
  CHECK(p.err.find("--plot needs -o FILE") != std::string::npos);
}

TEST_CASE("numerical failure exits 1 with a status, not numbers", "[unit]") {
  const auto r = run_tapdyn("lyapunov --system logistic --ic 1.5 --iterations 1000");
  CHECK(r.status == 1);
  CHECK(r.out.find("escaped") != std::string::npos);
  CHECK(r.out.find("nan") == std::string::npos);
}

TEST_CASE("a data file says how to reproduce itself", "[unit]") {
  TempDir d("cli_repro");
  const std::string f = d.file("sweep.dat");
  const auto r = run_tapdyn("sweep --system com-map --param gamma=1:20:40 --random-ics 2 --transient 200 --record 5 -o '" + f + "'");
  REQUIRE(r.status == 0);
  const std::string first = tapdyn::testing::slurp(f);
  const auto t = tapdyn::read_table_text(f);
  std::string command;
  for (const auto& l : t.header)
    if (l.rfind("command: ", 0) == 0) command = l.substr(9);
  REQUIRE(command.rfind("tapdyn sweep", 0) == 0);
  fs::remove(f);
  // Rerun the recorded command verbatim (minus the program name).
  const auto again = run_tapdyn(command.substr(7));
  REQUIRE(again.status == 0);
  CHECK(tapdyn::testing::slurp(f) == first);
  CHECK(first.find("# gamma = ") == std::string::npos);  // swept, so not listed as fixed
  CHECK(first.find("# param gamma = 1:20:40") != std::string::npos);
  CHECK(first.find("# transient = 200") != std::string::npos);
}

TEST_CASE("systems lists the catalogue and describes one entry", "[unit]") {
  const auto all = run_tapdyn("systems");
  CHECK(all.status == 0);
  for (const char* name : {"com-map", "holmes", "bouncing-ball", "standard", "logistic", "henon", "lozi", "ikeda"})
    CHECK(all.out.find(name) != std::string::npos);
  const auto one = run_tapdyn("systems com-map");
  CHECK(one.status == 0);
  CHECK(one.out.find("rho = 0.9  in (0, 1]") != std::string::npos);
  CHECK(one.out.find("physical parameters") != std::string::npos);
  CHECK(run_tapdyn("systems nosuch").status == 2);
}

TEST_CASE("lyapunov -o writes lambda and stderr columns", "[unit]") {
  TempDir d("cli_lyap");
  const std::string f = d.file("l.dat");
  const auto r = run_tapdyn("lyapunov --system henon --iterations 1e4 --ic 0.1,0.1 --ic 0,0 -o '" + f + "'");
  REQUIRE(r.status == 0);
  const auto t = tapdyn::read_table_text(f);
  CHECK(t.columns == std::vector<std::string>{"ic", "lambda_1", "lambda_2", "stderr_1", "stderr_2"});
  CHECK(tapdyn::read_table_rows(f).size() == 2);
  CHECK(r.out.find("Kaplan-Yorke") != std::string::npos);
}

TEST_CASE("a write error on standard output is an error, however small the output", "[unit]") {
  // /dev/full accepts the open and fails every write with ENOSPC (issue 14: these exited 0).
  if (!fs::exists("/dev/full")) return;
  for (const char* args : {"systems", "lyapunov --system henon --iterations 1000", "orbit --system henon --record 5 -o -"}) {
    CAPTURE(args);
    TempDir d("cli_full");
    const std::string err = d.file("err.txt");
    const std::string cmd = std::string("'") + TAPDYN_EXE + "' " + args + " >/dev/full 2>'" + err + "' </dev/null";
    const int rc = std::system(cmd.c_str());
    const std::string text = tapdyn::testing::slurp(err);
    CAPTURE(text);
    CHECK((WIFEXITED(rc) ? WEXITSTATUS(rc) : -1) == 2);
    CHECK(text.find("cannot write to standard output") != std::string::npos);
  }
}

TEST_CASE("SIGINT and SIGTERM remove the temporary and keep the previous output", "[unit]") {
  // Issue 14: every interrupted run left FILE.tmp.<pid> behind (49 MB after 1 s of a sweep).
  for (int sig : {SIGINT, SIGTERM}) {
    CAPTURE(sig);
    TempDir d("cli_signal");
    const std::string out = d.file("sweep.dat");
    { std::ofstream(out) << "previous\n"; }
    // A sweep that runs for minutes: 2e5 values of a logistic orbit of 1e4 points each.
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::execl(TAPDYN_EXE, TAPDYN_EXE, "sweep", "--system", "logistic", "--param", "r=3.6:4:200000", "--record",
              "10000", "--threads", "1", "-o", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Wait until the run has opened its temporary (it is then computing).
    bool started = false;
    for (int i = 0; i < 500 && !started; ++i) {
      for (const auto& e : fs::directory_iterator(d.path))
        if (e.path().filename().string().rfind("sweep.dat.tmp.", 0) == 0) started = true;
      if (!started) ::usleep(10000);
    }
    REQUIRE(started);
    ::kill(pid, sig);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    CHECK(WIFSIGNALED(status));  // the shell reports 128 + sig (130, 143)
    CHECK(WTERMSIG(status) == sig);
    CHECK(tapdyn::testing::slurp(out) == "previous\n");
    for (const auto& e : fs::directory_iterator(d.path))
      CHECK(e.path().filename().string() == "sweep.dat");
  }
}
