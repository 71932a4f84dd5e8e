// SPDX-License-Identifier: MIT
// The Hamiltonian case reader (typed, strict, through RunConfig's field visitor) and the merge of
// flags with a case file (by which flags were given, not by comparing with defaults).
#include <fstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/hamiltonian/case.hpp"
#include "tapdyn/hamiltonian/run.hpp"

using namespace tapdyn::hamiltonian;
using Catch::Matchers::Contains;
using tapdyn::testing::TempDir;

namespace {
std::string write_case(const TempDir& d, const std::string& name, const std::string& extra) {
  const std::string path = d.file(name);
  std::ofstream f(path);
  f << "kind = \"hamiltonian\"\nsystem = \"bec\"\nscheme = \"pair\"\n" << extra << "\ngamma = [1.0, -1.0]\nx = [0.3, -0.3]\ny = [0.1, 0.1]\n";
  return path;
}
}  // namespace

TEST_CASE("case file: a value of the wrong type or range names the file, line, key and what is allowed", "[unit]") {
  TempDir d("ham_case");
  struct Bad {
    std::string line, says;
  };
  // Issue 14: each of these used to run with a default (1000 steps, dt 0.001, omega0 1, vortices).
  const Bad cases[] = {
      {"steps = 1.5", "key 'steps' = 1.5; must be an integer"},
      {"steps = \"100\"", "key 'steps' = \"100\"; must be an integer"},
      {"steps = 0", "key 'steps' = 0; must be >= 1"},
      {"dt = 0", "key 'dt' = 0; must be finite and non-zero"},
      {"dt = \"abc\"", "key 'dt' = \"abc\"; must be a number"},
      {"dt = nan", "key 'dt' = nan; must be finite and non-zero"},
      {"omega0 = \"fast\"", "key 'omega0' = \"fast\"; must be a number"},
      {"radius = -1", "key 'radius' = -1; must be finite, > 0 and <= 1e150"},
      {"trap = -0.5", "key 'trap' = -0.5; must be finite and >= 0"},
      {"space_dimension = 4", "key 'space_dimension' = 4; must be 1, 2 or 3"},
      {"kirchhoff_units = 1", "key 'kirchhoff_units' = 1; must be true or false"},
      {"config = 5", "key 'config' = 5; must be a string"},
      {"frobnicate = 1", "unknown key 'frobnicate'; known: system, scheme, config, dt, steps"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.line);
    // The bad line is line 4, after kind, system and scheme.
    const std::string path = write_case(d, "bad.toml", c.line);
    CHECK_THROWS_AS(read_case_file(path), tapdyn::InvalidArgument);
    CHECK_THROWS_WITH(read_case_file(path), Contains("case file '" + path + "' line 4") && Contains(c.says));
  }
  {
    // `system = 3` used to run vortices.
    const std::string path = d.file("system.toml");
    std::ofstream(path) << "kind = \"hamiltonian\"\nsystem = 3\n";
    CHECK_THROWS_WITH(read_case_file(path), Contains("line 2: key 'system' = 3; must be a string"));
    std::ofstream(path) << "kind = \"hamiltonian\"\nsystem = \"fluid\"\n";
    CHECK_THROWS_WITH(read_case_file(path), Contains("key 'system' = \"fluid\"; must be vortices, magnets or bec"));
  }
  {
    const std::string path = d.file("array.toml");
    std::ofstream(path) << "kind = \"hamiltonian\"\ngamma = [1.0, \"2\"]\nx = [0.0, 1.0]\n";
    CHECK_THROWS_WITH(read_case_file(path), Contains("key 'gamma' holds \"2\"; must hold finite numbers only"));
  }
  CHECK_THROWS_AS(read_case_file(d.path.string()), tapdyn::IoError);  // a directory is not a case file
  CHECK_THROWS_AS(read_case_file(d.file("missing.toml")), tapdyn::IoError);
}

TEST_CASE("case file: the keys it sets, with their types", "[unit]") {
  TempDir d("ham_case_ok");
  const std::string path = write_case(d, "ok.toml", "dt = 2\nsteps = 50\nomega0 = 0.5\nkirchhoff_units = true");
  const CaseFile c = read_case_file(path);
  CHECK(c.settings.integrate.dt == 2.0);  // an integer is a number
  CHECK(c.settings.integrate.steps == 50);
  CHECK(c.settings.omega0 == 0.5);
  CHECK(c.settings.kirchhoff_units);
  CHECK(c.keys == std::set<std::string>{"system", "scheme", "dt", "steps", "omega0", "kirchhoff_units"});
  CHECK(c.gamma == std::vector<double>{1.0, -1.0});
}

TEST_CASE("flags given on the command line win over the case file, even at their default value", "[unit]") {
  TempDir d("ham_merge");
  const std::string path =
      write_case(d, "c.toml", "omega0 = 0.5\nradius = 2.0\ndt = 0.01\nsteps = 20\nkirchhoff_units = true");
  RunConfig flags;
  flags.case_file = path;
  {
    const RunConfig r = resolve(flags);  // nothing given: the file fills every key it sets
    CHECK(r.omega0 == 0.5);
    CHECK(r.radius == 2.0);
    CHECK(r.integrate.dt == 0.01);
    CHECK(r.integrate.steps == 20);
    CHECK(r.kirchhoff_units);
    CHECK(r.system == "bec");
    CHECK(r.scheme == "pair");
  }
  // Issue 12: `--omega0 1` and `--radius 1` equal the defaults and were overridden by the file.
  flags.omega0 = 1.0;
  flags.radius = 1.0;
  flags.kirchhoff_units = false;
  flags.integrate.steps = 1000;
  flags.scheme = "gauss4";
  flags.given = {"omega0", "radius", "kirchhoff_units", "steps", "scheme"};
  const RunConfig r = resolve(flags);
  CHECK(r.omega0 == 1.0);
  CHECK(r.radius == 1.0);
  CHECK_FALSE(r.kirchhoff_units);
  CHECK(r.integrate.steps == 1000);
  CHECK(r.scheme == "gauss4");
  CHECK(r.integrate.dt == 0.01);  // not given: from the file
}

TEST_CASE("a flag gets the checks of its key, named as the flag", "[unit]") {
  struct Bad {
    std::string key, says;
    void (*set)(RunConfig&);
  };
  const Bad cases[] = {
      {"dt", "--dt = 0; must be finite and non-zero", [](RunConfig& c) { c.integrate.dt = 0.0; }},
      {"steps", "--steps = 0; must be >= 1", [](RunConfig& c) { c.integrate.steps = 0; }},
      {"omega0", "--omega0 = inf; must be finite", [](RunConfig& c) { c.omega0 = HUGE_VAL; }},
      {"radius", "--radius = -1; must be finite, > 0 and <= 1e150 (R^2 finite)", [](RunConfig& c) { c.radius = -1.0; }},
      {"space_dimension", "--space-dimension = 0; must be 1, 2 or 3", [](RunConfig& c) { c.space_dimension = 0; }},
      {"record_every", "--record-every = 0; must be >= 1", [](RunConfig& c) { c.integrate.record_every = 0; }},
      {"seed", "--seed = -3; must be >= 0", [](RunConfig& c) { c.seed = -3; }},
  };
  for (const auto& b : cases) {
    CAPTURE(b.key);
    RunConfig c;
    b.set(c);
    c.given = {b.key};
    CHECK_THROWS_WITH(resolve(c), b.says);
  }
}
