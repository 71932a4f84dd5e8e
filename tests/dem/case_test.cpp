// SPDX-License-Identifier: MIT
// Case files: loading, overrides, and one clear message per kind of bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/units.hpp"
#include "tapdyn/dem/case.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using namespace tapdyn;
using namespace tapdyn::dem;
using tapdyn::testing::TempDir;
using Catch::Matchers::Contains;

namespace {
std::string source(const char* rel) { return std::string(TAPDYN_SOURCE_DIR) + "/" + rel; }
}  // namespace

TEST_CASE("the paper's cases load and build", "[unit]") {
  for (const char* f : {"data/cases/fig2.toml", "data/cases/fig4.toml", "data/cases/fig5.toml", "data/cases/fig6.toml"}) {
    CAPTURE(f);
    const DemCase c = load_case(source(f));
    const DemSetup s = build(c);
    CHECK(s.params.n_spheres() == c.n_spheres);
    CHECK_THAT(s.params.restitution(), WithinRel(c.restitution, 1e-15));
    CHECK(s.y0.size() == static_cast<std::size_t>(c.n_spheres));
  }
  const DemCase c5 = load_case(source("data/cases/fig5.toml"));
  CHECK(c5.floor == "periodic");
  CHECK(c5.amplitude == 0.15);
  CHECK(c5.tap_start == 0.4);
}

TEST_CASE("overrides (--set) reach every kind of field", "[unit]") {
  DemCase c;
  apply_setting(c, "n_spheres=7");
  apply_setting(c, "k1=2e7");
  apply_setting(c, "floor=periodic");
  apply_setting(c, "write_trajectories=false");
  CHECK(c.n_spheres == 7);
  CHECK(c.k1 == 2e7);
  CHECK(c.floor == "periodic");
  CHECK_FALSE(c.write_trajectories);
  CHECK_THROWS_WITH(apply_setting(c, "diamter=0.2"), Contains("unknown case key 'diamter'") && Contains("diameter"));
  CHECK_THROWS_WITH(apply_setting(c, "k1=abc"), Contains("--set k1"));
  CHECK_THROWS_WITH(apply_setting(c, "k1"), Contains("KEY=VALUE"));
}

TEST_CASE("case files: unknown keys and wrong types are rejected, listing the valid keys", "[unit]") {
  TempDir d("dem_case");
  const std::string path = d.file("c.toml");
  {
    std::ofstream(path) << "kind = \"dem\"\nn_spheres = 5\ndiamter = 0.2\n";
  }
  CHECK_THROWS_WITH(load_case(path), Contains("unknown case key 'diamter'") && Contains("valid keys: kind, title, n_spheres"));
  {
    std::ofstream(path) << "kind = \"dem\"\nn_spheres = 5.5\n";
  }
  CHECK_THROWS_WITH(load_case(path), Contains("'n_spheres'") && Contains("integer"));
  {
    std::ofstream(path) << "kind = \"dem\"\nk1 = \"stiff\"\n";
  }
  CHECK_THROWS_WITH(load_case(path), Contains("'k1'") && Contains("number"));
  {
    std::ofstream(path) << "k1 = = 3\n";
  }
  CHECK_THROWS_AS(load_case(path), tapdyn::InvalidArgument);
  CHECK_THROWS_AS(load_case(d.file("missing.toml")), tapdyn::IoError);
}

TEST_CASE("bad physical input: one message naming the key and the constraint", "[unit]") {
  struct Bad {
    const char* set;
    const char* says;
  };
  const Bad cases[] = {
      {"n_spheres=0", "n_spheres = 0; must be >= 1"},
      {"diameter=-0.2", "diameter = -0.2; must be > 0"},
      {"diameter=0", "diameter = 0; must be > 0"},
      {"density=0", "density = 0; must be > 0"},
      {"k1=-1", "k1 = -1; must be > 0"},
      {"restitution=1.2", "restitution = 1.2; must be in (0, 1), i.e. K2 = K1/e^2 > K1"},
      {"restitution=1", "restitution = 1;"},
      {"tap_duration=0", "tap_duration = 0; must be > 0"},
      {"tap_start=-0.1", "tap_start = -0.1; a tap must not start before t = 0"},
      {"initial_gap=-0.01", "initial_gap = -0.01; initial positions would overlap"},
      {"floor=tapping", "floor = 'tapping'"},
      {"duration=0", "duration = 0"},
  };
  for (const auto& b : cases) {
    CAPTURE(b.set);
    DemCase c;
    apply_setting(c, b.set);
    CHECK_THROWS_WITH(build(c), Contains(b.says));
  }
}

TEST_CASE("case values may carry a unit; one of another dimension is refused", "[unit]") {
  DemCase c;
  apply_setting(c, "amplitude=1.5mm");
  CHECK(c.amplitude == 1.5 * (1e-3 / 1e-2));  // mm -> cm: the one product convert_unit computes
  apply_setting(c, "frequency=10 Hz");
  CHECK(c.frequency == 10.0);
  apply_setting(c, "amplitude=0.0015");  // a bare number is in the documented unit (cm)
  CHECK(c.amplitude == 0.0015);
  CHECK_THROWS_WITH(apply_setting(c, "amplitude=3s"), Contains("--set amplitude is a length (cm); 's' is a time"));
  CHECK_THROWS_WITH(apply_setting(c, "tap_duration=5cm"), Contains("is a time (s)"));
  CHECK_THROWS_WITH(apply_setting(c, "restitution=0.9cm"), Contains("is a pure number"));
  TempDir d("dem_case_units");
  const std::string path = d.file("u.toml");
  std::ofstream(path) << "amplitude = \"1.5 mm\"\ndensity = \"2500 kg/m^3\"\n";
  const DemCase u = load_case(path);
  CHECK(u.amplitude == 1.5 * (1e-3 / 1e-2));
  CHECK(u.density == 2500.0 * (1.0 / 1e3));
  std::ofstream(path) << "tap_duration = \"0.05 m\"\n";
  CHECK_THROWS_WITH(load_case(path), Contains("case key 'tap_duration'") && Contains("is a time (s)"));
}

TEST_CASE("every real-valued case key documents its unit or is a pure number by name", "[unit]") {
  // The unit a bare value is taken in comes from the key's description: a physical key without one
  // would take any written unit as an error and hide its own. The pure numbers are listed here.
  const std::vector<std::string> pure = {"restitution", "steps_per_contact", "max_overlap_fraction"};
  DemCase c;
  visit_fields(c, [&](std::string_view name, auto& ref, const char* doc) {
    using T = std::remove_reference_t<decltype(ref)>;
    if constexpr (std::is_same_v<T, double>) {
      CAPTURE(name, doc);
      const bool is_pure = std::find(pure.begin(), pure.end(), name) != pure.end();
      CHECK(unit_in_text(doc).empty() == is_pure);
    }
  });
}
