// SPDX-License-Identifier: MIT
#include <cmath>
#include <limits>
#include <random>
#include <cstring>
#include <cstdlib>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

using namespace tapdyn;

TEST_CASE("format_double round-trips exactly", "[unit]") {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = format_double(x);
    REQUIRE(std::strtod(s.c_str(), nullptr) == x);  // shortest round-trip is exact by definition
  }
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(1e300) == "1e+300");
}

TEST_CASE("parse_double accepts numbers and rejects the rest with a named message", "[unit]") {
  CHECK(parse_double("1e-3", "x") == 1e-3);
  CHECK(parse_double("+2.5", "x") == 2.5);
  CHECK(parse_double(" -4 ", "x") == -4.0);
  for (const char* bad : {"", "abc", "1.5x", "nan", "NaN", "inf", "-inf", "1e999", "1,5"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(parse_double(bad, "--set gamma"), InvalidArgument);
  }
  CHECK_THROWS_WITH(parse_double("nan", "--set gamma"), Catch::Contains("--set gamma") && Catch::Contains("finite"));
}

TEST_CASE("parse_integer accepts exact integers including 1e6", "[unit]") {
  CHECK(parse_integer("1e6", "n") == 1000000);
  CHECK(parse_integer("-3", "n") == -3);
  CHECK_THROWS_AS(parse_integer("1.5", "n"), InvalidArgument);
  CHECK_THROWS_AS(parse_integer("1e20", "n"), InvalidArgument);
}
