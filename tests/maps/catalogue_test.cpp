// SPDX-License-Identifier: MIT
#include "support/catalogue_conformance.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/maps/catalogue.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;
using namespace tapdyn::maps;

TEST_CASE("every catalogue entry is complete and builds with its defaults", "[unit]") {
  REQUIRE(map_catalogue().size() == builtin_map_count);  // the run-time alternatives follow the built-ins
  testing::check_catalogue(map_catalogue(), SystemKind::map, [](const std::string& name) { return make_map(name); });
  for (const SystemInfo* e : map_catalogue()) {  // maps also have a box of random ICs and a usual picture
    CAPTURE(e->name);
    CHECK(e->ic_low.size() == e->variables.size());
    CHECK(e->ic_high.size() == e->variables.size());
    CHECK(e->plot_variable < static_cast<int>(e->variables.size()));
  }
}

TEST_CASE("catalogue rejects unknown names and out-of-range values", "[unit]") {
  CHECK_THROWS_WITH(make_map("henon2"), Catch::Contains("unknown system 'henon2'") && Catch::Contains("henon"));
  const std::vector<Assignment> bad_name{{"delta", 1.0}};
  CHECK_THROWS_WITH(make_map("henon", bad_name), Catch::Contains("unknown parameter 'delta'") && Catch::Contains("a, b"));
  const std::vector<Assignment> rho{{"rho", 1.5}};
  CHECK_THROWS_WITH(make_map("com-map", rho), Catch::Contains("rho = 1.5") && Catch::Contains("(0, 1]"));
  const std::vector<Assignment> rho0{{"rho", 0.0}};
  CHECK_THROWS_AS(make_map("com-map", rho0), InvalidArgument);
  const std::vector<Assignment> r{{"r", 4.5}};
  CHECK_THROWS_AS(make_map("logistic", r), InvalidArgument);
  const std::vector<Assignment> e{{"e", 1.0}};
  CHECK_NOTHROW(make_map("bouncing-ball", e));  // e = 1 (elastic) is allowed
}

TEST_CASE("com-map converts physical parameters", "[unit]") {
  // Paper's Fig. 2/6 taps: a = d = 0.2 cm, e = 0.9, tap of 0.05 s (ω = π/0.05) every 0.1 s, N = 20.
  const std::vector<Assignment> phys{{"a", 0.002}, {"e", 0.9}, {"N", 20}};
  const auto m = std::get<ComMap>(make_map("com-map", phys));
  const double omega = std::numbers::pi / 0.05;
  CHECK(m.rho == 0.9);
  CHECK_THAT(m.period, WithinRel(2 * std::numbers::pi, 1e-15));  // P = ωT = (π/0.05)·0.1
  CHECK_THAT(m.gamma, WithinRel(2 * omega * omega * 0.002 * 1.9 / (9.81 / 20), 1e-15));
  const std::vector<Assignment> mixed{{"a", 0.002}, {"gamma", 3.0}};
  CHECK_THROWS_WITH(make_map("com-map", mixed), Catch::Contains("cannot be combined"));
  const std::vector<Assignment> bad_n{{"N", 0}};
  CHECK_THROWS_AS(make_map("com-map", bad_n), InvalidArgument);
}

TEST_CASE("parameters given with a unit are converted to the declared one, other dimensions refused", "[unit]") {
  // The com-map's physical amplitude is in m, the tap maps' in cm: "0.2cm" means the same tap to both.
  const std::vector<Assignment> in_cm{{"a", 0.2, "cm"}, {"e", 0.9}, {"N", 20}};
  const std::vector<Assignment> in_m{{"a", 0.2 * (1e-2 / 1.0)}, {"e", 0.9}, {"N", 20}};  // convert_unit's product
  CHECK(std::get<ComMap>(make_map("com-map", in_cm)).gamma == std::get<ComMap>(make_map("com-map", in_m)).gamma);
  const std::vector<Assignment> tap_mm{{"a_cm", 2.0, "mm"}};
  CHECK(std::get<TappedBallMap>(make_map("tapped-ball", tap_mm)).a == 2.0 * (1e-3 / 1e-2));
  const std::vector<Assignment> wrong{{"a", 0.05, "s"}};
  CHECK_THROWS_WITH(make_map("com-map", wrong), Catch::Contains("com-map parameter a is a length (m); 's' is a time"));
  const std::vector<Assignment> pure{{"gamma", 3.0, "cm"}};
  CHECK_THROWS_WITH(make_map("com-map", pure), Catch::Contains("is a pure number"));
}
