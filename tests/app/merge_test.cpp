// SPDX-License-Identifier: MIT
#include <filesystem>
#include <fstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/app/flow_sweep.hpp"
#include "tapdyn/app/sweep.hpp"

using namespace tapdyn;
using namespace tapdyn::app;
using testing::TempDir;

namespace {
std::string shard(const TempDir& d, const std::string& name, int k, int n, double b = 0.3) {
  SweepConfig c;
  c.system = "henon";
  c.sets = {{"b", b}};
  c.param = parse_param_range("a=1:1.2:12", "--param");
  c.orbit = {.transient = 10, .record = 2};
  c.shard = Shard{k, n};
  const std::string path = d.file(name);
  AtomicFile out(path);
  run_sweep(c, Provenance{"sweep", "tapdyn sweep --shard " + std::to_string(k) + "/" + std::to_string(n) +
                                      " -o " + name, {}, {}}, out, nullptr, false);
  out.commit();
  return path;
}
}  // namespace

TEST_CASE("merge refuses incomplete, duplicated or foreign shards", "[unit]") {
  TempDir d("merge");
  const auto s1 = shard(d, "s1", 1, 3), s2 = shard(d, "s2", 2, 3), s3 = shard(d, "s3", 3, 3);
  const auto other = shard(d, "o3", 3, 3, 0.2);
  const auto two = shard(d, "t2", 2, 2);
  auto merge = [&](std::vector<std::string> in) {
    AtomicFile out(d.file("m.dat"));
    merge_shards(in, out);
    out.commit();
  };
  CHECK_THROWS_WITH(merge({s1, s3}), Catch::Contains("shards 2 of 3 are missing"));
  CHECK_THROWS_WITH(merge({s1, s2, s2, s3}), Catch::Contains("given twice"));
  CHECK_THROWS_WITH(merge({s1, s2, other}), Catch::Contains("different runs"));
  CHECK_THROWS_WITH(merge({s1, s2, two}), Catch::Contains("is one of 3"));
  CHECK_FALSE(std::filesystem::exists(d.file("m.dat")));  // nothing written on error
  merge({s3, s1, s2});
  const auto t = read_table_text(d.file("m.dat"));
  // The merged command line is the unsharded one, writing the merged file.
  bool command_ok = false;
  for (const auto& l : t.header) {
    CHECK(l.rfind("shard = ", 0) == std::string::npos);
    if (l.rfind("command: ", 0) == 0) command_ok = l == "command: tapdyn sweep -o " + d.file("m.dat");
  }
  CHECK(command_ok);
  CHECK(read_table_rows(d.file("m.dat")).size() == 24);
}

TEST_CASE("merge verifies every shard's rows: truncated, edited and corrupted shards are refused", "[unit]") {
  // Issue 14: shards with deleted rows, a cut line, only a header, an extra column or a nan
  // merged with exit 0. Each shard now ends with its row count and FNV-1a hash.
  TempDir d("merge_damage");
  const auto s1 = shard(d, "s1", 1, 2), s2 = shard(d, "s2", 2, 2);
  const std::string good = testing::slurp(s2);
  REQUIRE(good.find("# shard check: rows = 12, fnv1a64 = ") != std::string::npos);
  auto damaged = [&](const std::string& text) {
    const std::string p = d.file("bad");
    std::ofstream(p, std::ios::binary) << text;
    AtomicFile out(d.file("m.dat"));
    merge_shards({s1, p}, out);
    out.commit();
  };
  std::size_t body = 0;  // the first data line: after the leading '#' lines
  while (body < good.size() && good[body] == '#') body = good.find('\n', body) + 1;
  const std::size_t trailer = good.rfind("# shard check");
  std::string deleted = good;
  deleted.erase(body, good.find('\n', body) + 1 - body);  // one row removed
  CHECK_THROWS_WITH(damaged(deleted), Catch::Contains("checksum"));
  CHECK_THROWS_WITH(damaged(good.substr(0, trailer - 7)), Catch::Contains("last line is cut"));  // cut in a row
  CHECK_THROWS_WITH(damaged(good.substr(0, trailer)), Catch::Contains("does not end with its '# shard check' line"));
  CHECK_THROWS_WITH(damaged(good.substr(0, good.size() - 3)), Catch::Contains("last line is cut"));
  CHECK_THROWS_WITH(damaged(good.substr(0, good.size() - 3) + "\n"), Catch::Contains("does not end with its '# shard check'"));
  CHECK_THROWS_WITH(damaged(good.substr(0, body)), Catch::Contains("it has a header only"));
  std::string nan = good;
  nan.replace(body, nan.find(' ', body) - body, "nan");
  CHECK_THROWS_WITH(damaged(nan), Catch::Contains("checksum"));
  // A consistent but wrong shard (its check line recomputed for the edited rows): the row
  // checks still refuse it.
  const std::string head = good.substr(0, body), rows = good.substr(body, trailer - body);
  auto rehashed = [&](const std::string& r) {
    long long n = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i] == '\n' && i > 0 && r[i - 1] != '\n') ++n;
    return head + r + shard_check_line(n, fnv1a(r));
  };
  std::string extra = rows;
  extra.insert(extra.find('\n'), " 7");
  CHECK_THROWS_WITH(damaged(rehashed(extra)), Catch::Contains("fields; the header names"));
  std::string inf = rows;
  inf.replace(0, inf.find(' '), "inf");
  CHECK_THROWS_WITH(damaged(rehashed(inf)), Catch::Contains("not a finite number"));
  CHECK_NOTHROW(damaged(rehashed(rows)));  // the recomputation itself is right
  std::filesystem::remove(d.file("m.dat"));
  CHECK_FALSE(std::filesystem::exists(d.file("m.dat")));
  // The undamaged pair merges, and the merged file has no shard check line.
  damaged(good);
  CHECK(testing::slurp(d.file("m.dat")).find("shard check") == std::string::npos);
}

TEST_CASE("flow sweep shards merge to the unsharded file, tallies summed", "[unit]") {
  // Issue 14: each shard's "orbits = …" line made merge call them different runs.
  TempDir d("merge_flow");
  auto run = [&](const std::string& name, Shard sh) {
    FlowSweepConfig c;
    c.system = "rossler";
    c.param = parse_param_range("c=2:6:6", "--param");
    const auto flow = flows::make_flow("rossler");
    c.section.plane = flows::parse_plane("x=0", flows::info(flow).variables);
    c.section.options.direction = flows::Direction::negative;
    c.section.crossings = 3;
    c.section.transient = 2;
    // Short enough that some orbits end short of crossings: the tally has several kinds.
    c.section.time_limit = 20.0;
    c.shard = sh;
    const std::string path = d.file(name);
    AtomicFile out(path);
    run_flow_sweep(c, Provenance{"sweep", "tapdyn sweep -o " + name, {}, {}}, out);
    out.commit();
    return path;
  };
  const auto whole = run("whole.dat", Shard{1, 1});
  const auto a = run("a.dat", Shard{1, 2}), b = run("b.dat", Shard{2, 2});
  AtomicFile out(d.file("whole.dat.merged"));
  merge_shards({b, a}, out);
  out.commit();
  std::string expected = testing::slurp(whole), merged = testing::slurp(d.file("whole.dat.merged"));
  // Everything but the command line (which names the output) is identical.
  auto drop_command = [](std::string t) {
    const auto i = t.find("# command: ");
    return t.erase(i, t.find('\n', i) + 1 - i);
  };
  CHECK(drop_command(merged) == drop_command(expected));
  CHECK(expected.find("short of crossings") != std::string::npos);
}
