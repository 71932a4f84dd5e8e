// SPDX-License-Identifier: MIT
// Peer check against AUTO-07p: the Henon fixed point's fold and flip (scripts/peers/auto-henon.sh).
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "support/catch.hpp"
#include "tapdyn/analysis/continuation.hpp"
#include "tapdyn/maps/henon.hpp"

using namespace tapdyn;
using namespace tapdyn::analysis;
using tapdyn::maps::HenonMap;
using Catch::Matchers::WithinAbs;

TEST_CASE("Henon fold and flip agree with AUTO-07p", "[peer]") {
  const std::string cmd = std::string("bash '") + TAPDYN_SOURCE_DIR + "/scripts/peers/auto-henon.sh' 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = ::pclose(p);
  if (WEXITSTATUS(rc) == 3) {
    // ctest marks this test skipped on this line (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt).
    WARN("SKIPPED: auto-07p is not installed; scripts/setup-deps.sh installs it");
    return;
  }
  REQUIRE(WEXITSTATUS(rc) == 0);
  double auto_lp = std::nan(""), auto_pd = std::nan("");
  std::istringstream in(out);
  for (std::string type, value; in >> type >> value;) (type == "LP" ? auto_lp : auto_pd) = std::stod(value);
  CAPTURE(out);
  REQUIRE(std::isfinite(auto_lp));
  REQUIRE(std::isfinite(auto_pd));
  const auto fam = [](double a) { return HenonMap{.a = a, .b = 0.3}; };
  const double a0 = 0.2, x0 = (-0.7 + std::sqrt(0.49 + 4 * a0)) / (2 * a0);
  const auto down = continue_orbit(fam, HenonMap::State(x0, 0.3 * x0), a0, -0.5, 1.0, {.direction = -1});
  const auto up = continue_orbit(fam, HenonMap::State(x0, 0.3 * x0), a0, -0.5, 1.0, {.direction = 1});
  REQUIRE(down.events.size() == 1);
  REQUIRE(up.events.size() == 1);
  // 1e-6: the agreement; AUTO prints 11 digits and locates to EPSS = 1e-10.
  CHECK_THAT(down.events[0].parameter, WithinAbs(auto_lp, 1e-6));
  CHECK_THAT(up.events[0].parameter, WithinAbs(auto_pd, 1e-6));
}
