// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/app/sweep.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;
using namespace tapdyn::app;
using testing::TempDir;

namespace {
void scan_to(const ScanConfig& c, const std::string& path, const std::string& status = "") {
  testing::run_to_files(path, status, [&](AtomicFile& out, AtomicFile* st) {
    run_scan2d(c, Provenance{"scan2d", "tapdyn scan2d (test)", {}, {}}, out, st);
  });
}

/// A scan of the Hénon map over a × b, with `iterations` for the exponent.
ScanConfig henon_scan(const char* a, const char* b, long long iterations) {
  ScanConfig c;
  c.system = "henon";
  c.param = parse_param_range(a, "--param");
  c.param2 = parse_param_range(b, "--param2");
  c.lyap.iterations = iterations;
  return c;
}
}  // namespace

TEST_CASE("scan2d of Henon: Sprott's exponent at (1.4, 0.3) and a fixed point at small a", "[physics]") {
  TempDir dir("scan");
  const ScanConfig c = henon_scan("a=0.2:1.4:4", "b=0.1:0.3:3", 200000);
  scan_to(c, dir.file("s.dat"), dir.file("st.dat"));
  bool found = false;
  for (const auto& row : read_table_rows(dir.file("s.dat"))) {
    if (row[0] == 1.4 && row[1] == 0.3) {
      found = true;
      // 3e-3: Sprott's digits plus ~4σ of a 2e5-iteration estimate (σ ≈ 7e-4).
      CHECK_THAT(row[3], WithinAbs(reference::henon_lambda1, 3e-3));
      CHECK(row[2] == 0);  // chaotic: no period
    }
    if (row[0] == 0.2) {
      CHECK(row[2] == 1);  // a = 0.2 < 3(1 − b)²/4: the stable fixed point
      CHECK(row[3] < 0);
    }
  }
  CHECK(found);
  CHECK(read_table_rows(dir.file("st.dat")).size() == 12);
}

TEST_CASE("scan2d shards merge into the unsharded file, blank lines included", "[physics]") {
  TempDir dir("scan_shards");
  ScanConfig c = henon_scan("a=0.5:1.6:7", "b=-0.3:0.3:5", 500);
  scan_to(c, dir.file("whole.dat"));
  std::vector<std::string> parts;
  for (int k = 1; k <= 4; ++k) {
    c.shard = Shard{k, 4};
    parts.push_back(dir.file("p" + std::to_string(k)));
    scan_to(c, parts.back());
  }
  AtomicFile out(dir.file("merged.dat"));
  merge_shards(parts, out);
  out.commit();
  CHECK(testing::data_lines(dir.file("merged.dat")) == testing::data_lines(dir.file("whole.dat")));
}

TEST_CASE("scan2d output is byte-identical for any thread count, escapes included", "[physics]") {
  TempDir dir("scan_threads");
  ScanConfig c;
  c.system = "henon";
  // a beyond ~1.43 escapes from the default IC: cheap cells among expensive ones, so
  // threads finish cells far out of order; 20 x 15 = 300 cells span several windows.
  c.param = parse_param_range("a=0.9:1.6:20", "--param");
  c.param2 = parse_param_range("b=0.1:0.3:15", "--param2");
  c.lyap.iterations = 500;
  c.threads = 1;
  scan_to(c, dir.file("t1.dat"), dir.file("s1.dat"));
  for (int threads : {2, 3}) {
    c.threads = threads;
    scan_to(c, dir.file("tn.dat"), dir.file("sn.dat"));
    CHECK(testing::slurp(dir.file("t1.dat")) == testing::slurp(dir.file("tn.dat")));
    CHECK(testing::slurp(dir.file("s1.dat")) == testing::slurp(dir.file("sn.dat")));
  }
  // Both kinds of cell occur (otherwise the case does not test what it says).
  const auto status = read_table_rows(dir.file("s1.dat"));
  const auto escaped = std::count_if(status.begin(), status.end(), [](const auto& r) { return r[2] == 1; });
  CHECK(escaped > 0);
  CHECK(escaped < static_cast<long>(status.size()));
}

TEST_CASE("scan2d rejects the same parameter twice", "[unit]") {
  ScanConfig c;
  c.system = "henon";
  c.param = parse_param_range("a=0:1:3", "--param");
  c.param2 = parse_param_range("a=0:1:3", "--param2");
  CHECK_THROWS_WITH(validate(c), Catch::Contains("both name 'a'"));
}
