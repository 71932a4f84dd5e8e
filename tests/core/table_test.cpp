// SPDX-License-Identifier: MIT
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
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

TEST_CASE("AtomicFile writes devices in place instead of renaming over them", "[unit]") {
  {
    AtomicFile f("/dev/null");
    f.write("# discarded\n");
    f.commit();
  }
  CHECK(fs::is_character_file("/dev/null"));  // still the device, not a regular file
  CHECK_NOTHROW(check_writable("/dev/null", "output file"));
}
