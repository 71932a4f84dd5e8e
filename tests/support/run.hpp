// SPDX-License-Identifier: MIT
#pragma once
// Runs the tapdyn executable and captures exit status, stdout and stderr; the CLI tests'
// shared check of refused input.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"

namespace tapdyn::testing {

struct RunResult {
  int status = -1;
  std::string out, err;
  /// Number of lines on stderr.
  int err_lines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Exit status of a run stopped by `timeout_seconds` (coreutils timeout's code).
inline constexpr int timed_out = 124;

/// Runs `TAPDYN_EXE args` through the shell (args are shell words); with `timeout_seconds`
/// the run is sent SIGTERM after that time (status `timed_out`).
inline RunResult run_tapdyn(const std::string& args, int timeout_seconds = 0) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const auto out = dir / ("tapdyn_cli_out_" + tag), err = dir / ("tapdyn_cli_err_" + tag);
  const std::string limit = timeout_seconds > 0 ? "timeout -k 5 " + std::to_string(timeout_seconds) + " " : "";
  const std::string cmd =
      limit + "'" + TAPDYN_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int rc = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// The bad-input contract (docs/design.md): `args` with `-o 'out'` appended exits 2 with one line on
/// stderr that contains `says`, and leaves no file at `out`.
inline void check_bad_input(const std::string& args, const std::string& says, const std::string& out) {
  CAPTURE(args);
  const RunResult r = run_tapdyn(args + " -o '" + out + "'");
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(r.err_lines() == 1);
  CHECK(r.err.find(says) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

/// A command line that must be refused, and a piece of its one-line message.
struct BadInput {
  std::string args, says;
};

/// Each `prefix + args + " -o 'OUT'"` must exit 2 with one line on stderr that contains `says`
/// and leave no OUT (bad input is refused before anything is written).
inline void check_refused(const std::vector<BadInput>& cases, const std::string& out, const std::string& prefix = "") {
  for (const auto& c : cases) {
    const std::string args = prefix + c.args + " -o '" + out + "'";
    CAPTURE(args);
    const auto r = run_tapdyn(args);
    CAPTURE(r.err);
    CHECK(r.status == 2);
    CHECK(r.err_lines() == 1);
    CHECK(r.err.find(c.says) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace tapdyn::testing
