// SPDX-License-Identifier: MIT
// tapdyn fit from the command line: help, bad input (one line, exit 2, no file), a fit of a short
// DEM run of the Fig. 5 column.
#include <filesystem>
#include <fstream>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using tapdyn::testing::run_tapdyn;
using tapdyn::testing::TempDir;
namespace fs = std::filesystem;

namespace {
const std::string source_dir = TAPDYN_SOURCE_DIR;

/// A taps.dat header (the case keys the fit reads) and `rows` data lines of resting-column taps.
void write_taps(const std::string& path, int rows) {
  std::ofstream f(path);
  f << "# tapdyn test\n# n_spheres = 20\n# restitution = 0.9\n# gravity = 981\n# floor = periodic\n"
       "# amplitude = 0.15\n# tap_duration = 0.05\n# frequency = 10\n# min_flight = 5e-04\n"
       "# tap t_start[s] com_y_start[cm] com_v_start[cm/s] outcome chatters t_takeoff[s] com_y_takeoff[cm] "
       "v_takeoff[cm/s] floor_v_takeoff[cm/s] t_apex[s] com_y_apex[cm] impacted t_impact[s] phase_impact[1] "
       "v_impact[cm/s] floor_y_impact[cm] floor_v_impact[cm/s]\n";
  for (int n = 0; n < rows; ++n)
    f << n << " " << 0.4 + 0.1 * n << " 2 0 0 1 " << 0.4004 + 0.1 * n << " 2.0036 17.5 9.42 " << 0.4168 + 0.1 * n
      << " 2.16 1 " << 0.4168 + 0.1 * n << " 0.168 2.0 0.13 4.8\n";
}
}  // namespace

TEST_CASE("fit --help names the models, the units and the observables", "[unit]") {
  const auto r = run_tapdyn("fit --help");
  CHECK(r.status == 0);
  for (const char* s : {"com-map", "tapped-ball-2e", "a_cm", "one-step", "theta_next", "--plot"}) {
    CAPTURE(s);
    CHECK(r.out.find(s) != std::string::npos);
  }
}

TEST_CASE("fit bad input: one line on stderr, exit 2, no output file", "[unit]") {
  TempDir d("fit_bad");
  const std::string out = d.file("fit.dat"), taps = d.file("taps.dat"), few = d.file("few.dat"), other = d.file("other.dat");
  write_taps(taps, 12);
  write_taps(few, 2);
  {
    std::ofstream f(other);
    f << "# tapdyn 0.2.0 sweep\n# gamma ic period\n1 0 1\n";
  }
  struct Case {
    std::string args;
    const char* says;
  };
  const Case cases[] = {
      {"fit --model com-mapp --input " + taps, "did you mean 'com-map'"},
      {"fit --model holmes --input " + other, "not section data"},
      {"fit --model tapped-ball-2e --input " + few, "needs at least"},
      {"fit --model com-map --input " + few, "needs at least 5 consecutive taps with an impact"},
      {"fit --model com-map --input " + taps + " --set a=0.0015", "'a' has no unit; use a_cm"},
      {"fit --model tapped-ball --input " + taps + " --set tau=0.05", "use tau_s"},
      {"fit --model tapped-ball --input " + taps + " --set a_cm=-1", "a_cm = -1; must be > 0"},
      {"fit --model tapped-ball --input " + taps + " --free gamma", "'gamma' is not a parameter of tapped-ball"},
      {"fit --model tapped-ball --input " + taps + " --observables rise,apex", "'apex' is not an observable"},
      {"fit --model tapped-ball --input " + d.file("missing.dat"), "missing.dat"},
  };
  for (const auto& c : cases) tapdyn::testing::check_bad_input(c.args, c.says, out);
}

TEST_CASE("fit of a short DEM run of the Fig. 5 column", "[physics]") {
  // 6 taps of the 20-sphere Fig. 5 column (a = 0.15 cm, e = 0.9): ~1 s of DEM.
  TempDir d("fit_dem");
  const std::string dir = d.file("run");
  const auto dem = run_tapdyn("dem --case " + source_dir + "/data/cases/fig5.toml --set duration=1.0 "
                              "--set write_trajectories=false --set write_energy=false --set write_com=false -o " + dir);
  REQUIRE(dem.status == 0);
  const std::string out = d.file("fit.dat");
  // e is held: the column lands and settles within the tap whatever its landing restitution (the
  // residuals do not depend on e), so only the launch restitution is identified.
  const auto r = run_tapdyn("fit --model tapped-ball-2e --fix e=0.1 --input " + dir + "/taps.dat -o " + out);
  CAPTURE(r.err, r.out);
  REQUIRE(r.status == 0);
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0][0] == 0.0);  // converged
  // The DEM launches the column at v_takeoff = 17.5 cm/s = (1 + e_launch) aπ/τ with aπ/τ = 9.42 cm/s:
  // e_launch ≈ 0.86 (measured 0.861 on 10 taps, 2026-12-17); the band [0.8, 0.95] is that value
  // ± the spread of v_takeoff over taps (±0.05 cm/s) and the rise's weight, with a margin.
  CHECK(rows[0][1] > 0.8);
  CHECK(rows[0][1] < 0.95);
  const std::string text = tapdyn::testing::slurp(out);
  CHECK(text.find("# command: tapdyn fit --model tapped-ball-2e") != std::string::npos);
  CHECK(text.find("fix e = 0.1") != std::string::npos);
}
