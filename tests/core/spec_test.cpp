// SPDX-License-Identifier: MIT
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/spec.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;

TEST_CASE("parameter ranges: grid values hit both ends exactly", "[unit]") {
  const ParamRange r = parse_param_range("gamma=0.1:60:2000", "--param");
  CHECK(r.name == "gamma");
  CHECK(r.count == 2000);
  CHECK(r.value(0) == 0.1);
  CHECK(r.value(1999) == 60.0);
  CHECK_THAT(r.value(1000), WithinRel(0.1 + 1000 * (59.9 / 1999), 1e-15));
  // Decimal grids come out as typed (the weighted form rounds once more kindly than from + k·step).
  const ParamRange d = parse_param_range("r=2.8:3.5:8", "--param");
  CHECK(d.value(3) == 3.1);
  for (long long i = 1; i < r.count; ++i) CHECK(r.value(i) > r.value(i - 1));  // monotone
  const ParamRange g = parse_param_range("k=1:100:3:log", "--param");
  CHECK(g.scale == GridScale::log);
  CHECK_THAT(g.value(1), WithinRel(10.0, 1e-14));  // geometric midpoint
  CHECK(parse_param_range("r=3.2", "--param").count == 1);
}

TEST_CASE("parameter ranges: bad input is rejected with the allowed form", "[unit]") {
  CHECK_THROWS_WITH(parse_param_range("gamma=5:1:10", "--param"), Catch::Contains("FROM must be <= TO"));
  CHECK_THROWS_WITH(parse_param_range("gamma=0:1:0", "--param"), Catch::Contains("must be >= 1"));
  CHECK_THROWS_WITH(parse_param_range("gamma=0:1:-4", "--param"), Catch::Contains("must be >= 1"));
  CHECK_THROWS_WITH(parse_param_range("gamma=0:1:10:log", "--param"), Catch::Contains("log grid"));
  CHECK_THROWS_WITH(parse_param_range("gamma=0:nan:10", "--param"), Catch::Contains("finite"));
  CHECK_THROWS_WITH(parse_param_range("gamma=0:1:10:cubic", "--param"), Catch::Contains("allowed: lin, log"));
  CHECK_THROWS_AS(parse_param_range("gamma", "--param"), InvalidArgument);
  CHECK_THROWS_AS(parse_param_range("=1:2:3", "--param"), InvalidArgument);
  CHECK_THROWS_AS(parse_param_range("g=1:2", "--param"), InvalidArgument);
}

TEST_CASE("shards partition any grid into contiguous slices", "[unit]") {
  for (long long size : {1LL, 7LL, 2000LL}) {
    for (long long n = 1; n <= std::min(size, 9LL); ++n) {
      long long next = 0;
      for (long long k = 1; k <= n; ++k) {
        const Shard s{k, n};
        CHECK(s.begin(size) == next);
        CHECK(s.end(size) >= s.begin(size));
        next = s.end(size);
      }
      CHECK(next == size);
    }
  }
  CHECK(parse_shard("2/8", "--shard").index == 2);
  CHECK_THROWS_AS(parse_shard("0/8", "--shard"), InvalidArgument);
  CHECK_THROWS_AS(parse_shard("9/8", "--shard"), InvalidArgument);
  CHECK_THROWS_AS(parse_shard("1-8", "--shard"), InvalidArgument);
}

TEST_CASE("assignments and lists", "[unit]") {
  const Assignment a = parse_assignment("rho=0.85", "--set");
  CHECK(a.name == "rho");
  CHECK(a.value == 0.85);
  CHECK_THROWS_AS(parse_assignment("rho", "--set"), InvalidArgument);
  CHECK_THROWS_AS(parse_assignment("rho=inf", "--set"), InvalidArgument);
  CHECK(parse_list("1,0.5", "--ic") == std::vector<double>{1.0, 0.5});
  CHECK_THROWS_AS(parse_list("1,,2", "--ic"), InvalidArgument);
}

TEST_CASE("parameter intervals NAME=FROM:TO", "[unit]") {
  const ParamInterval r = parse_param_interval("r=2.8:3.56995", "--param");
  CHECK(r.name == "r");
  CHECK(r.from == 2.8);
  CHECK(r.to == 3.56995);
  CHECK(parse_param_interval("gamma=5:1.3", "--param").from == 5.0);  // either order: the direction is a flag
  CHECK_THROWS_WITH(parse_param_interval("r=2.8", "--param"), "--param 'r=2.8': expected NAME=FROM:TO");
  CHECK_THROWS_WITH(parse_param_interval("r=1:2:3", "--param"), "--param 'r=1:2:3': expected NAME=FROM:TO");
  CHECK_THROWS_WITH(parse_param_interval("2.8:3", "--param"), "--param '2.8:3': expected NAME=FROM:TO");
  CHECK_THROWS_WITH(parse_param_interval("r=a:3", "--param"), Catch::Contains("--param FROM"));
}
