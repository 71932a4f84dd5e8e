// SPDX-License-Identifier: MIT
// Peer check against SciPy's solve_ivp with events (scripts/peers/scipy_lorenz.py): one-step
// Poincaré images of Lorenz z = 27 section points, crossing times and positions.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"

using namespace tapdyn;
using namespace tapdyn::flows;

TEST_CASE("Lorenz section images agree with SciPy solve_ivp events", "[peer]") {
  using State = Lorenz::State;
  SectionOptions o;
  o.integrator.method = Method::rkf78;
  o.integrator.rtol = o.integrator.atol = 1e-12;
  const PoincareMap<Lorenz> map(Lorenz{}, State(0.0, 0.0, 1.0), 27.0, o);
  // Five section points on the attractor: crossings of an orbit from (1, 1, 1) after t = 50.
  std::vector<State> starts;
  State x(1.0, 1.0, 1.0);
  flows::detail::integrate_to(Lorenz{}, x, 0.0, 50.0, o.integrator);
  double t = 50.0;
  for (int i = 0; i < 5; ++i) {
    const Crossing c = map.next(x, t);
    REQUIRE(c.status == Status::ok);
    x = c.state;
    t = c.time;
    starts.push_back(x);
  }
  const std::string dir = std::string(TAPDYN_BINARY_DIR);
  const std::string in = dir + "/scipy_peer_starts.txt", out = dir + "/scipy_peer_images.txt";
  {
    std::ofstream f(in);
    f.precision(17);
    for (const auto& p : starts) f << p(0) << ' ' << p(1) << ' ' << p(2) << '\n';
  }
  // The first python3 that has SciPy (Debian's python3-scipy serves /usr/bin/python3); exit 3: none.
  const std::string cmd = std::string("for p in python3 /usr/bin/python3; do if $p -c 'import scipy' 2>/dev/null; then ") +
                          "exec $p '" + TAPDYN_SOURCE_DIR + "/scripts/peers/scipy_lorenz.py' images DOP853 1e-12 1e-12 '" +
                          in + "' '" + out + "' 2>&1; fi; done; exit 3";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string log;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) log += buf;
  const int rc = ::pclose(p);
  if (WEXITSTATUS(rc) == 3) {
    // ctest marks this test skipped on this line (SKIP_REGULAR_EXPRESSION in tests/CMakeLists.txt).
    WARN("SKIPPED: no python3 with SciPy; scripts/setup-deps.sh --peers installs python3-scipy");
    return;
  }
  CAPTURE(log);
  REQUIRE(WEXITSTATUS(rc) == 0);
  std::ifstream f(out);
  std::vector<std::vector<double>> rows;
  for (double a, b, c, d; f >> a >> b >> c >> d;) rows.push_back({a, b, c, d});
  REQUIRE(rows.size() == starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Crossing c = map.next(starts[i], 0.0);
    REQUIRE(c.status == Status::ok);
    CAPTURE(i, c.time, rows[i][0]);
    // Both codes at rtol = atol = 1e-12 locate the crossing on their continuous extensions
    // (SciPy: brentq on the dense output); at 1e-13 they agree to 2e-13 in t and 2.3e-12 in
    // position over 200 points (docs/performance.md, "Flows"), so per-crossing errors at 1e-12
    // are ~1e-11. 1e-10 (t) and 1e-9 (position) leave two orders of margin and still fail for
    // a wrong crossing, a wrong direction or a step-wise linear locator (errors ~1e-4 at these steps).
    CHECK(std::abs(c.time - rows[i][0]) < 1e-10);
    CHECK(std::hypot(c.state(0) - rows[i][1], c.state(1) - rows[i][2]) < 1e-9);
    CHECK(std::abs(rows[i][3] - 27.0) < 1e-10);  // SciPy's event point lies on the section too
  }
}
