// SPDX-License-Identifier: MIT
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/output_set.hpp"
#include "tapdyn/core/table.hpp"

using namespace tapdyn;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("tapdyn_table_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("AtomicFile shows the file only after commit", "[unit]") {
  const fs::path d = temp_dir();
  const std::string path = (d / "out.dat").string();
  {
    AtomicFile f(path);
    f.write("# header\n1 2\n");
    CHECK_FALSE(fs::exists(path));
    f.commit();
  }
  CHECK(fs::exists(path));
  const std::string path2 = (d / "never.dat").string();
  {
    AtomicFile f(path2);
    f.write("partial");
  }  // destroyed without commit, as on an exception
  CHECK_FALSE(fs::exists(path2));
  for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  CHECK_THROWS_AS(AtomicFile("/nonexistent-dir/x.dat"), IoError);
  CHECK_THROWS_WITH(check_writable("/nonexistent-dir/x.dat", "output file"), Catch::Contains("does not exist"));
  CHECK_THROWS_AS(check_writable(d.string(), "output file"), IoError);
  fs::remove_all(d);
}

TEST_CASE("AtomicFile replaces an existing file whole and leaves no temporary", "[unit]") {
  const fs::path d = temp_dir();
  const std::string path = (d / "out.dat").string();
  const auto slurp = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  {
    AtomicFile f(path);
    f.write("old\n");
    f.commit();
  }
  {
    AtomicFile f(path);
    f.write("new, longer content\n");
    CHECK(slurp() == "old\n");  // the old file stays whole until the commit
    f.commit();
  }
  CHECK(slurp() == "new, longer content\n");
  {
    AtomicFile f(path);
    f.write("abandoned");
  }  // no commit: the previous file is untouched
  CHECK(slurp() == "new, longer content\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    ++entries;
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
  CHECK(entries == 1);
  fs::remove_all(d);
}

TEST_CASE("a table written by write_table round-trips through read_table_text", "[unit]") {
  const fs::path d = temp_dir();
  const std::string path = (d / "t.dat").string();
  Provenance p{"sweep", "tapdyn sweep --system henon", {}, {}};
  p.add("system", std::string("henon"));
  p.add("a", 1.4);
  p.note("status codes: 0 ok");
  write_table(path, p, {"a", "x", "y"}, "1.4 0.5 -0.25\n");
  const TableText t = read_table_text(path);
  CHECK(t.columns == std::vector<std::string>{"a", "x", "y"});
  CHECK(t.header.at(1) == "command: tapdyn sweep --system henon");
  CHECK(t.header.at(3) == "a = 1.4");
  const auto rows = read_table_rows(path);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0] == std::vector<double>{1.4, 0.5, -0.25});
  fs::remove_all(d);
}

TEST_CASE("shell_join quotes only where needed", "[unit]") {
  CHECK(shell_join(std::vector<std::string>{"tapdyn", "sweep", "--param", "gamma=0:1:10"}) ==
        "tapdyn sweep --param gamma=0:1:10");
  CHECK(shell_join(std::vector<std::string>{"a b", "it's"}) == "'a b' 'it'\\''s'");
}

TEST_CASE("AtomicFile refuses devices and pipes: outputs are regular files", "[unit]") {
  // Issue 14: a FIFO blocked the run forever and a device was written into.
  CHECK_THROWS_WITH(AtomicFile("/dev/null"), Catch::Contains("is not a regular file"));
  CHECK_THROWS_WITH(check_writable("/dev/zero", "output file"), Catch::Contains("is not a regular file"));
  CHECK(fs::is_character_file("/dev/null"));  // untouched
  const fs::path d = fs::temp_directory_path() / ("tapdyn_fifo_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string fifo = (d / "pipe").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(AtomicFile(fifo), Catch::Contains("is not a regular file"));
  fs::remove_all(d);
}

TEST_CASE("a temporary left by a killed run is removed by the next run on the same output", "[unit]") {
  const fs::path d = fs::temp_directory_path() / ("tapdyn_stale_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string out = (d / "x.dat").string();
  // A pid that cannot exist (above the kernel's pid_max of 4194304) stands for a dead process.
  const std::string stale = out + ".tmp.999999999";
  const std::string live = out + ".tmp.1";  // pid 1 is alive: its file is not ours to remove
  const std::string other = (d / "y.dat.tmp.999999999").string();  // another output's: left
  for (const auto& f : {stale, live, other}) std::ofstream(f) << "partial\n";
  {
    AtomicFile a(out);
    a.write("new\n");
    a.commit();
  }
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));
  fs::remove_all(d);
}

TEST_CASE("two outputs, or an output and an input, that are one file are refused", "[unit]") {
  const fs::path d = fs::temp_directory_path() / ("tapdyn_same_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string a = (d / "a.dat").string(), b = (d / "b.dat").string();
  std::ofstream(a) << "1\n";
  fs::create_hard_link(a, d / "hard.dat");
  fs::create_symlink(a, d / "soft.dat");
  CHECK_THROWS_WITH(check_distinct_paths({{a, "output file (-o)"}, {a, "--orbits"}}),
                    Catch::Contains("--orbits '") && Catch::Contains("is the same file as output file (-o)"));
  CHECK_THROWS_WITH(check_distinct_paths({{(d / "." / "b.dat").string(), "-o"}, {b, "--plot"}}), Catch::Contains("same file"));
  CHECK_THROWS_WITH(check_distinct_paths({{(d / "hard.dat").string(), "-o"}}, {{a, "--input"}}),
                    Catch::Contains("the input --input"));
  CHECK_THROWS_WITH(check_distinct_paths({{(d / "soft.dat").string(), "-o"}}, {{a, "--case"}}), Catch::Contains("--case"));
  CHECK_NOTHROW(check_distinct_paths({{a, "-o"}, {b, "--plot"}, {"-", "x"}, {"", "y"}}, {{"-", "z"}}));
  fs::remove_all(d);
}

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
/// No FILE.tmp.<pid> (or its .old backup) left in `d`.
bool no_temporaries(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
  return true;
}
/// The previous run's set: a.dat, b.dat and c.dat holding "old a" and so on.
void previous_set(const fs::path& d) {
  for (const char* n : {"a.dat", "b.dat", "c.dat"}) std::ofstream(d / n) << "old " << n[0] << "\n";
}
const std::vector<std::string> family{"a.dat", "b.dat", "c.dat", "a.png"};
/// The previous set is there as it was, with no temporary beside it; then `d` is removed.
void check_previous_set_and_remove(const fs::path& d) {
  CHECK(slurp(d / "a.dat") == "old a\n");
  CHECK(slurp(d / "b.dat") == "old b\n");
  CHECK(slurp(d / "c.dat") == "old c\n");
  CHECK(no_temporaries(d));
  fs::remove_all(d);
}
}  // namespace

TEST_CASE("OutputSet: the files appear together on commit, and the family's stale files go", "[unit]") {
  const fs::path d = temp_dir() / "set";
  fs::create_directories(d);
  previous_set(d);
  std::ofstream(d / "a.png") << "old picture\n";
  std::ofstream(d / "notes.txt") << "the user's\n";  // not of the family: kept
  {
    OutputSet set(d.string(), family);
    set.write("a.dat", "new a\n");
    set.write_table("b.dat", Provenance{"test", "test", {}, {}}, {"x"}, "1\n");
    CHECK(slurp(d / "a.dat") == "old a\n");  // nothing replaced before commit
    CHECK(slurp(d / "c.dat") == "old c\n");
    set.commit();
    CHECK(set.paths() == std::vector<std::string>{(d / "a.dat").string(), (d / "b.dat").string()});
  }
  CHECK(slurp(d / "a.dat") == "new a\n");
  CHECK(slurp(d / "b.dat").find("# x\n1\n") != std::string::npos);
  // c.dat and a.png belong to an earlier run of this kind, which this run did not write.
  CHECK_FALSE(fs::exists(d / "c.dat"));
  CHECK_FALSE(fs::exists(d / "a.png"));
  CHECK(fs::exists(d / "notes.txt"));
  CHECK(no_temporaries(d));
  {
    OutputSet set(d.string(), family);
    set.write("c.dat", "never\n");
  }  // destroyed without commit (an exception in the run): nothing changes
  CHECK_FALSE(fs::exists(d / "c.dat"));
  CHECK(slurp(d / "a.dat") == "new a\n");
  CHECK(no_temporaries(d));
  fs::remove_all(d);
}

TEST_CASE("OutputSet: a failure in the last file leaves the previous set intact", "[unit]") {
  const fs::path d = temp_dir() / "set_fail";
  fs::create_directories(d);
  SECTION("the last file does not fit (a full disk: the flush at commit fails)") {
    previous_set(d);
    // RLIMIT_FSIZE makes writes past 64 KiB fail with EFBIG, as ENOSPC would on a full disk (tests
    // run as root, so a read-only directory would not stop them). SIGXFSZ ignored: the write fails.
    struct rlimit old {};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 64 * 1024;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    bool threw = false;
    try {
      OutputSet set(d.string(), family);
      set.write("a.dat", "new a\n");
      set.write("b.dat", "new b\n");
      set.write("c.dat", std::string(100 * 1024, 'c'));  // buffered (1 MiB stdio buffer): fails at commit
      set.commit();
    } catch (const IoError& e) {
      threw = true;
      CHECK_THAT(e.what(), Catch::Contains("c.dat"));
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    CHECK(threw);
  }
  SECTION("the last file cannot be renamed (a directory in its place): the renames before it are undone") {
    previous_set(d);
    fs::remove(d / "c.dat");
    fs::create_directory(d / "c.dat");
    std::ofstream(d / "c.dat" / "inside") << "x\n";
    OutputSet set(d.string(), family);
    set.write("a.dat", "new a\n");
    set.write("b.dat", "new b\n");
    set.write("c.dat", "new c\n");
    CHECK_THROWS_WITH(set.commit(), Catch::Contains("c.dat") && Catch::Contains("none of this run's files"));
    CHECK(fs::is_directory(d / "c.dat"));
    fs::remove_all(d / "c.dat");
    std::ofstream(d / "c.dat") << "old c\n";  // for the common checks below
  }
  check_previous_set_and_remove(d);
}

TEST_CASE("OutputSet: SIGTERM before the commit removes every temporary of the set", "[unit]") {
  const fs::path d = temp_dir() / "set_signal";
  fs::create_directories(d);
  previous_set(d);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // As in tapdyn's main: no earlier handler (Catch2 installs its own for SIGTERM, to which the
    // cleanup would hand the signal).
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
    install_signal_cleanup();
    OutputSet set(d.string(), family);
    set.write("a.dat", "new a\n");
    set.write("b.dat", "new b\n");
    set.write("c.dat", "new c\n");
    set.finish();  // finished (flushed, closed) temporaries are still the cleanup's to remove
    for (const auto& t : set.temporaries())
      if (!fs::exists(t)) ::_exit(3);
    std::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  check_previous_set_and_remove(d);
}

TEST_CASE("AtomicFile: a non-finite value in a data row is a numerical failure, and nothing is written", "[unit]") {
  const fs::path dir = fs::temp_directory_path() / ("tapdyn_nonfinite_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "t.dat").string();
  for (const char* row : {"1 nan 2\n", "1 -inf\n", "INF 3\n", "2 -nan(0x8000)\n", "0 1 Infinity"}) {
    CAPTURE(row);
    AtomicFile f(path);
    f.write("# provenance: nan and inf in comments are text\n# a b\n0 1 2\n");
    // A row split across two writes is still one row.
    const std::string r(row);
    CHECK_THROWS_AS((f.write(r.substr(0, 3)), f.write(r.substr(3)), f.commit()), NumericalFailure);
    CHECK_FALSE(fs::exists(path));
    CHECK(fs::is_empty(dir));  // no temporary either
  }
  {
    // Status words and numbers that merely contain the letters are results.
    AtomicFile f(path);
    f.write("# a status\n1 non_finite 2.5e-300 -1e+308\n2 info nano 0x1p-3 inflow\n");
    f.commit();
  }
  CHECK(fs::exists(path));
  fs::remove_all(dir);
}
