// SPDX-License-Identifier: MIT
// The flow subcommands as a user meets them: poincare, lyapunov and sweep on flows, dimension.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

namespace {
/// Value of the `# key = value` header line of a data file ("" if absent).
std::string header_value(const std::string& path, const std::string& key) {
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# " + key + " = ", 0) == 0) return line.substr(key.size() + 5);
  return "";
}
/// Header lines except the command line (which names the thread count).
std::string header_without_command(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#", 0) == 0 && line.rfind("# command:", 0) != 0) out += line + "\n";
  return out;
}
}  // namespace

TEST_CASE("systems lists flows beside maps and describes one", "[unit]") {
  const auto all = run_tapdyn("systems");
  REQUIRE(all.status == 0);
  CHECK(all.out.find("henon ") != std::string::npos);
  for (const char* name : {"lorenz", "rossler", "duffing", "pendulum", "henon-heiles"}) {
    CAPTURE(name);
    CHECK(all.out.find(std::string(name) + " ") != std::string::npos);
  }
  CHECK(all.out.find("flow  Lorenz") != std::string::npos);
  CHECK(all.out.find("map   ") != std::string::npos);
  const auto one = run_tapdyn("systems lorenz");
  REQUIRE(one.status == 0);
  CHECK(one.out.find("variables: x y z") != std::string::npos);
  CHECK(one.out.find("rho = 28") != std::string::npos);
  const auto none = run_tapdyn("systems nosuch");
  CHECK(none.status == 2);
  CHECK(none.err_lines() == 1);
  CHECK(none.err.find("henon-heiles") != std::string::npos);  // the list names flows too
  for (const char* sub : {"poincare", "dimension"}) {
    const auto h = run_tapdyn(std::string(sub) + " --help");
    CHECK(h.status == 0);
    CHECK(h.out.find("Example") != std::string::npos);
  }
}

TEST_CASE("poincare on Lorenz z = 27: every row on the plane, times increasing", "[unit]") {
  TempDir d("poincare_lorenz");
  const std::string out = d.file("lorenz.dat");
  const auto r = run_tapdyn("poincare --system lorenz --plane z=27 --crossings 120 --transient 3 -o '" + out + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto text = tapdyn::read_table_text(out);
  CHECK(text.columns == std::vector<std::string>{"t", "direction", "x", "y", "z"});
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 120);
  double t_prev = 0.0;
  for (const auto& row : rows) {
    // The crossing is located by Brent's method to 1e-12 of the step on the dense output:
    // |z - 27| is at round-off; 1e-10 is the issue's bound.
    CHECK(std::abs(row[4] - 27.0) <= 1e-10);
    CHECK(row[1] == 1.0);
    // z increasing through 27 means zdot = x y - beta z > 0 there.
    CHECK(row[2] * row[3] - 8.0 / 3.0 * 27.0 > 0.0);
    CHECK(row[0] > t_prev);
    t_prev = row[0];
  }
  CHECK(header_value(out, "orbit 0").find("status = ok, crossings = 120") != std::string::npos);
  // --direction both doubles the count per unit time: compare the times of a both-run.
  const std::string both = d.file("both.dat");
  REQUIRE(run_tapdyn("poincare --system lorenz --plane z=27 --direction both --crossings 40 -o '" + both + "'").status == 0);
  const auto rb = tapdyn::read_table_rows(both);
  REQUIRE(rb.size() == 40);
  for (std::size_t i = 1; i < rb.size(); ++i) CHECK(rb[i][1] == -rb[i - 1][1]);  // up and down alternate
}

TEST_CASE("poincare bad input: one line, exit 2, no file", "[unit]") {
  TempDir d("poincare_bad");
  const std::string out = d.file("out.dat");
  check_refused({
      {"poincare --system lorenz --plane 0*x=1", "normal"},
      {"poincare --system lorenz --plane w=1", "unknown variable 'w'"},
      {"poincare --system lorenz --plane z", "no '='"},
      {"poincare --system nosuch --plane z=1", "unknown flow 'nosuch'"},
      {"poincare --system lorenz --plane z=27 --crossings -1", "--crossings = -1"},
      {"poincare --system lorenz --plane z=27 --crossings 0", "--crossings = 0"},
      {"poincare --system lorenz --plane z=27 --transient -2", "--transient = -2"},
      {"poincare --system lorenz --plane z=27 --time 0", "--time = 0"},
      {"poincare --system lorenz --plane z=27 --direction up", "unknown direction 'up'"},
      {"poincare --system lorenz --plane z=27 --stepper rk4", "unknown integrator 'rk4'"},
      {"poincare --system lorenz --plane z=27 --ic 1,2", "needs 3"},
      {"poincare --system lorenz --plane z=27 --set sigma=-1", "sigma = -1"},
      {"poincare --system lorenz", "--plane"},
      {"poincare --system lorenz --strobe 0", "forced"},
      {"poincare --system duffing --strobe 0 --plane x=0", "only one"},
      {"poincare --system lorenz --plane z=27 --axes x,w", "--axes"},
      {"poincare --system duffing --strobe 0 --henon", "--henon locates crossings of a --plane section"},
      {"sweep --system henon --param a=1:1.4:3 --henon", "--henon applies to flows"},
      // Issue 14: accepted before, although outside the documented range or never finishing.
      {"poincare --system duffing --strobe 7", "--strobe = 7; must be a forcing phase in [0, 2 pi)"},
      {"poincare --system duffing --strobe -1", "--strobe = -1"},
      {"poincare --system lorenz --plane z=27 --crossings 5 --max-dt 1e-320", "needs more than 1e12 steps"},
      {"lyapunov --system lorenz --time 10 --interval 10", "fewer QR intervals than --blocks"},
      {"lyapunov --system lorenz --time 10 --transient 1 --interval 1e-200", "more than 1e9 QR intervals"},
  }, out);
  for (const auto& e : fs::directory_iterator(d.path)) FAIL("stray file " << e.path());
}

TEST_CASE("poincare: a section not reached in time keeps the points found, exit 1", "[unit]") {
  TempDir d("poincare_short");
  const std::string never = d.file("never.dat");
  const auto r = run_tapdyn("poincare --system lorenz --plane z=1000 --crossings 10 --time 30 -o '" + never + "'");
  CHECK(r.status == 1);
  CHECK(r.err.find("found 0 of 10 crossings") != std::string::npos);
  REQUIRE(fs::exists(never));
  CHECK(header_value(never, "orbit 0").find("status = not_converged") != std::string::npos);
  CHECK(tapdyn::read_table_rows(never).empty());
  // A time limit shorter than N crossings need: the k found are kept and counted.
  const std::string part = d.file("part.dat");
  const auto p = run_tapdyn("poincare --system lorenz --plane z=27 --crossings 1000 --time 15 -o '" + part + "'");
  CHECK(p.status == 1);
  const auto rows = tapdyn::read_table_rows(part);
  CHECK(rows.size() > 5);  // mean return time to z = 27 is about 0.75 time units
  CHECK(rows.size() < 1000);
  CHECK(p.err.find("found " + std::to_string(rows.size()) + " of 1000 crossings") != std::string::npos);
  for (const auto& row : rows) CHECK(row[0] <= 15.0);
}

TEST_CASE("poincare: a blow-up is a reported status, not NaN rows", "[unit]") {
  TempDir d("poincare_blowup");
  // Softening Duffing (beta = -1) from x = 2: x'' ~ x^3 blows up in finite time (t ~ 0.9).
  for (const char* section : {"--strobe 0", "--plane v=0"}) {
    CAPTURE(section);
    const std::string out = d.file("blow.dat");
    const auto r = run_tapdyn(std::string("poincare --system duffing --set beta=-1 --ic 2,0 --crossings 5 ") + section +
                              " -o '" + out + "'");
    CAPTURE(r.err);
    CHECK(r.status == 1);
    REQUIRE(fs::exists(out));
    const std::string status = header_value(out, "orbit 0");
    CHECK((status.find("status = escaped") != std::string::npos || status.find("status = non_finite") != std::string::npos));
    for (const auto& row : tapdyn::read_table_rows(out))
      for (double v : row) CHECK(std::isfinite(v));
    fs::remove(out);
  }
}

TEST_CASE("poincare: stroboscopic section of the forced Duffing oscillator", "[unit]") {
  TempDir d("poincare_strobe");
  const std::string out = d.file("duffing.dat");
  REQUIRE(run_tapdyn("poincare --system duffing --strobe 0 --crossings 20 -o '" + out + "'").status == 0);
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 20);
  const double period = 2.0 * 3.14159265358979323846 / 1.2;
  // Sample k (1-based) at t = k T exactly up to the rounding of k*T.
  for (std::size_t k = 0; k < rows.size(); ++k) CHECK(std::abs(rows[k][0] - static_cast<double>(k + 1) * period) <= 1e-12 * rows[k][0]);
}

TEST_CASE("poincare: Henon-Heiles orbits keep their energy on the section", "[unit]") {
  TempDir d("poincare_hh");
  const std::string out = d.file("hh.dat");
  // Two orbits on E = 1/8 with x = 0, py = 0: px from the energy.
  const auto ic = [](double y) {
    const double px = std::sqrt(0.25 - y * y + 2.0 * y * y * y / 3.0);
    std::ostringstream s;
    s.precision(17);
    s << "0," << y << "," << px << ",0";
    return s.str();
  };
  const auto r = run_tapdyn("poincare --system henon-heiles --plane x=0 --crossings 30 --ic " + ic(0.1) + " --ic " +
                            ic(-0.2) + " -o '" + out + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 60);
  for (const auto& row : rows) {
    CHECK(std::abs(row[2]) <= 1e-10);  // on x = 0
    CHECK(row[4] > 0.0);                // + direction: xdot = px > 0
    const double e = 0.5 * (row[4] * row[4] + row[5] * row[5] + row[2] * row[2] + row[3] * row[3]) +
                     row[2] * row[2] * row[3] - row[3] * row[3] * row[3] / 3.0;
    // Energy drifts by the integrator's local errors (rtol = atol = 1e-10) over ~30 returns.
    CHECK(std::abs(e - 0.125) <= 1e-7);
  }
}

TEST_CASE("lyapunov on Lorenz: the full spectrum sums to -(sigma + 1 + beta)", "[unit]") {
  TempDir d("lyapunov_lorenz");
  const std::string out = d.file("ly.dat");
  const auto r = run_tapdyn("lyapunov --system lorenz --time 100 --transient 10 --interval 0.5 --blocks 5 -o '" + out + "'");
  CAPTURE(r.err, r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("Kaplan-Yorke dimension") != std::string::npos);
  const auto rows = tapdyn::read_table_rows(out);
  REQUIRE(rows.size() == 1);
  REQUIRE(rows[0].size() == 7);
  const double sum = rows[0][1] + rows[0][2] + rows[0][3];
  // Exact identity Σλ = <tr J> = -(σ + 1 + β) for the full spectrum; the error is the
  // integrator's (rtol 1e-10 per interval), far below the issue's 1e-6 relative.
  CHECK(std::abs(sum + (10.0 + 1.0 + 8.0 / 3.0)) <= 1e-6 * (10.0 + 1.0 + 8.0 / 3.0));
  // Maps still refuse flow flags and flows refuse --iterations.
  const auto m = run_tapdyn("lyapunov --system henon --time 10");
  CHECK(m.status == 2);
  CHECK(m.err.find("apply to flows") != std::string::npos);
  const auto fl = run_tapdyn("lyapunov --system lorenz --iterations 100");
  CHECK(fl.status == 2);
  CHECK(fl.err.find("--iterations applies to maps") != std::string::npos);
}

TEST_CASE("dimension: --system and --input of the same orbit agree exactly", "[unit]") {
  TempDir d("dimension");
  const std::string c1 = d.file("c1.dat"), orbit = d.file("orbit.dat"), c2 = d.file("c2.dat");
  const auto a = run_tapdyn("dimension --system henon --points 3000 --transient 500 -o '" + c1 + "'");
  CAPTURE(a.err);
  REQUIRE(a.status == 0);
  CHECK(a.out.find("D2 = ") != std::string::npos);
  REQUIRE(run_tapdyn("orbit --system henon --transient 500 --record 3000 -o '" + orbit + "'").status == 0);
  const auto b = run_tapdyn("dimension --input '" + orbit + "' --columns x,y -o '" + c2 + "'");
  CAPTURE(b.err);
  REQUIRE(b.status == 0);
  // Same points (the orbit file's numbers round-trip exactly) and the same options: the
  // C(r) rows and the fitted slope are identical.
  CHECK(data_lines(c1) == data_lines(c2));
  CHECK(header_value(c1, "D2") == header_value(c2, "D2"));
  const double d2 = std::stod(header_value(c1, "D2"));
  // 3000 points: a loose sanity window around 1.21 (the 2e4-point check is in tests/analysis).
  CHECK(std::abs(d2 - tapdyn::reference::henon_correlation_dimension) < 0.1);
  const auto rows = tapdyn::read_table_rows(c1);
  int fitted = 0;
  for (const auto& row : rows) fitted += row[3] == 1.0;
  CHECK(fitted == 10);  // --fit-points default
  // Bad input.
  const std::string bad = d.file("bad.dat");
  for (const char* args : {"dimension --system henon --input x.dat", "dimension", "dimension --input /nonexistent.dat",
                           "dimension --input ORBIT --columns x,w", "dimension --system henon --plane x=0",
                           "dimension --system henon --points 1"}) {
    std::string s = args;
    if (const auto k = s.find("ORBIT"); k != std::string::npos) s.replace(k, 5, "'" + orbit + "'");
    CAPTURE(s);
    const auto r = run_tapdyn(s + " -o '" + bad + "'");
    CHECK(r.status == 2);
    CHECK(r.err_lines() == 1);
    CHECK_FALSE(fs::exists(bad));
  }
}

TEST_CASE("sweep on a flow: byte-identical for 1 and 2 threads", "[unit]") {
  TempDir d("flow_sweep");
  const std::string one = d.file("one.dat"), two = d.file("two.dat");
  const std::string args = "sweep --system rossler --param c=2:6:6 --plane x=0 --direction - --crossings 8 --transient 10";
  const auto r1 = run_tapdyn(args + " --threads 1 -o '" + one + "'");
  CAPTURE(r1.err);
  REQUIRE(r1.status == 0);
  REQUIRE(run_tapdyn(args + " --threads 2 -o '" + two + "'").status == 0);
  CHECK(data_lines(one) == data_lines(two));
  CHECK(header_without_command(one) == header_without_command(two));
  const auto text = tapdyn::read_table_text(one);
  CHECK(text.columns == std::vector<std::string>{"c", "ic", "crossing", "t", "direction", "x", "y", "z"});
  const auto rows = tapdyn::read_table_rows(one);
  REQUIRE(rows.size() == 6 * 8);
  for (const auto& row : rows) {
    CHECK(std::abs(row[5]) <= 1e-10);  // on x = 0
    CHECK(row[4] == -1.0);
    CHECK(row[2] >= 11.0);  // crossings counted from the start; the first 10 are the transient
  }
  // Map-only flags are refused for flows, flow flags for maps.
  const auto bad = run_tapdyn("sweep --system rossler --param c=2:6:3 --plane x=0 --lyapunov");
  CHECK(bad.status == 2);
  const auto bad2 = run_tapdyn("sweep --system logistic --param r=2:3:3 --plane x=0");
  CHECK(bad2.status == 2);
  const auto bad3 = run_tapdyn("sweep --system rossler --param q=2:6:3 --plane x=0");
  CHECK(bad3.status == 2);
  CHECK(bad3.err.find("unknown parameter 'q'") != std::string::npos);
}

TEST_CASE("a flow orbit that blows up in finite time ends as escaped, not in a hang", "[unit]") {
  // Issue 14: the flow Lyapunov code had no escape check inside an interval and spun forever
  // on this orbit (poincare reports it escaped at t = 0.176).
  const auto r = run_tapdyn("lyapunov --system duffing --set beta=-1 --ic 10,10 --time 10 --transient 0 --blocks 5");
  CAPTURE(r.out, r.err);
  CHECK(r.status == 1);
  CHECK(r.out.find("status escaped") != std::string::npos);
}
