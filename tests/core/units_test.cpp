// SPDX-License-Identifier: MIT
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/units.hpp"

using Catch::Matchers::Contains;

using namespace tapdyn;

TEST_CASE("units: a bare number is taken in the declared unit, a written unit is converted", "[unit]") {
  CHECK(parse_in_unit("0.15", "cm", "amplitude") == 0.15);
  // Conversion factors are exact decimal definitions; the results are the nearest doubles of
  // value·(f_from/f_to), so compared with the same product (one rounding of the ratio and one of the product).
  CHECK(parse_in_unit("1.5 mm", "cm", "amplitude") == 1.5 * (1e-3 / 1e-2));
  CHECK(parse_in_unit("0.15cm", "m", "a") == 0.15 * (1e-2 / 1.0));
  CHECK(parse_in_unit("10 Hz", "Hz", "frequency") == 10.0);
  CHECK(parse_in_unit("10 1/s", "Hz", "frequency") == 10.0);
  CHECK(parse_in_unit("9.81 m/s^2", "cm/s^2", "g") == 9.81 * (1.0 / 1e-2));
  CHECK(parse_in_unit("2500 kg/m^3", "g/cm^3", "density") == 2500.0 * (1.0 / 1e3));
  CHECK(parse_in_unit("1e5 N/m", "dyn/cm", "k1") == 1e5 * (1.0 / 1e-3));
  CHECK(parse_in_unit("50 ms", "s", "tap_duration") == 50.0 * (1e-3 / 1.0));
  CHECK(parse_in_unit("-2.5e-3", "m", "x") == -2.5e-3);
  CHECK(parse_in_unit("+3 cm", "cm", "x") == 3.0);
}

TEST_CASE("units: another dimension, an unknown unit and a bad number are one-line errors", "[unit]") {
  CHECK_THROWS_WITH(parse_in_unit("3s", "cm", "--set amplitude"),
                    Contains("--set amplitude is a length (cm); 's' is a time"));
  CHECK_THROWS_WITH(parse_in_unit("10 Hz", "rad/s", "--set omega"), Contains("omega = 2 pi f"));
  CHECK_THROWS_WITH(parse_in_unit("1 furlong", "m", "--set a"), Contains("unknown unit 'furlong'"));
  CHECK_THROWS_WITH(parse_in_unit("1.5.3", "m", "--set a"), Contains("must be a finite decimal number"));
  CHECK_THROWS_WITH(parse_in_unit("inf cm", "cm", "--set a"), Contains("must be a finite"));
  CHECK_THROWS_WITH(parse_in_unit("1e308 m", "um", "--set a"), Contains("must be finite"));
  // A system's own scaled units are not physical: only a bare number (or that very unit) passes.
  CHECK(parse_in_unit("2 rad/time", "rad/time", "--set omega") == 2.0);
  CHECK_THROWS_WITH(parse_in_unit("2 rad/s", "rad/time", "--set omega"), Contains("give a bare number"));
  // A pure number cannot take a length.
  CHECK_THROWS_WITH(parse_in_unit("0.9 cm", "1", "--set e"), Contains("is a pure number (1)"));
}

TEST_CASE("units: assignments keep the unit as written; units are found in descriptions", "[unit]") {
  const Assignment a = parse_assignment("a=1.5mm", "--set");
  CHECK(a.name == "a");
  CHECK(a.value == 1.5);
  CHECK(a.unit == "mm");
  CHECK(parse_assignment("gamma=3", "--set").unit.empty());
  CHECK(unit_in_text("sphere diameter d (cm)") == "cm");
  CHECK(unit_in_text("time step (s); 0: chosen by the time-step rule") == "s");
  CHECK(unit_in_text("coefficient of restitution e in (0, 1); K2 = K1/e^2").empty());
  CHECK(unit_in_text("Walton-Braun loading stiffness K1 (dyn/cm)") == "dyn/cm");
  CHECK_THAT(known_units("cm"), Contains("mm") && Contains("m") && !Contains("Hz"));
}
