// SPDX-License-Identifier: MIT
#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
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
