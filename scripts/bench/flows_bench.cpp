// SPDX-License-Identifier: MIT
// Flows benchmark (issue 5): the library side of scripts/bench-flows.sh, driving lib/flows
// directly (no CLI). Peers doing the same jobs: scripts/peers/scipy_lorenz.py and
// scripts/peers/xppaut-lorenz.sh. Figures and discussion: docs/performance.md ("Flows").
//
//   flows_bench section METHOD RTOL ATOL T_END OUT
//       Lorenz (10, 28, 8/3) from (1, 1, 1): integrate to t = 100 (transient), then record every
//       crossing of z = 27 with dz/dt > 0 up to t = T_END. Prints "crossings N seconds S"; S is
//       the wall time of the whole job (transient included), measured around the computation.
//       OUT: one line per crossing, "t x y z" (%.17g).
//   flows_bench images METHOD RTOL ATOL IN OUT
//       For each point "x y z" of IN (on z = 27), the next crossing of z = 27 with dz/dt > 0
//       starting from it at t = 0 (the one-step Poincaré image). OUT: "t x y z" per point.
//   flows_bench integrate METHOD RTOL ATOL T_END
//       the same orbit, stepped to T_END by the stepper PoincareMap uses (detail::Stepper), with
//       no section: the integration cost alone. Prints "steps N seconds S".
//   flows_bench spectrum METHOD RTOL ATOL TIME INTERVAL
//       flow_lyapunov_spectrum from (1, 1, 1), transient 100, QR every INTERVAL, TIME averaging,
//       20 blocks. Prints "seconds S l1 l2 l3 se1 se2 se3 sum".
// METHOD: dopri5 or rkf78. Exit status 2 on bad arguments, 1 on a numerical failure.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/flows/integrate.hpp"
#include "tapdyn/flows/lyapunov.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"

namespace {
using clk = std::chrono::steady_clock;
using tapdyn::flows::Lorenz;
using State = Lorenz::State;

constexpr double transient = 100.0;  // same in every code (scripts/bench-flows.sh)

double seconds_since(clk::time_point t0) { return std::chrono::duration<double>(clk::now() - t0).count(); }

tapdyn::flows::SectionOptions section_options(const std::string& method, double rtol, double atol) {
  tapdyn::flows::SectionOptions o;
  o.integrator.method = tapdyn::flows::parse_method(method);
  o.integrator.rtol = rtol;
  o.integrator.atol = atol;
  o.direction = tapdyn::flows::Direction::positive;
  return o;
}

struct Row {
  double t;
  State x;
};

void write_rows(const std::string& path, const std::vector<Row>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw tapdyn::IoError("cannot write " + path);
  for (const auto& r : rows) std::fprintf(f, "%.17g %.17g %.17g %.17g\n", r.t, r.x(0), r.x(1), r.x(2));
  std::fclose(f);
}

int section(const std::string& method, double rtol, double atol, double t_end, const std::string& out) {
  const Lorenz lorenz;
  const tapdyn::flows::PoincareMap<Lorenz> map(lorenz, State(0.0, 0.0, 1.0), 27.0, section_options(method, rtol, atol));
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(t_end));
  const auto t0 = clk::now();
  State x(1.0, 1.0, 1.0);
  tapdyn::flows::detail::integrate_to(lorenz, x, 0.0, transient, map.options().integrator);
  double t = transient;
  for (;;) {
    const tapdyn::flows::Crossing c = map.next(x, t);
    if (c.status != tapdyn::Status::ok) {
      std::fprintf(stderr, "flows_bench: crossing after t = %g: %s\n", t, std::string(to_string(c.status)).c_str());
      return 1;
    }
    if (c.time > t_end) break;
    x = c.state;
    t = c.time;
    rows.push_back({t, x});
  }
  const double s = seconds_since(t0);
  write_rows(out, rows);
  std::printf("crossings %zu seconds %.6f\n", rows.size(), s);
  return 0;
}

int images(const std::string& method, double rtol, double atol, const std::string& in, const std::string& out) {
  const tapdyn::flows::PoincareMap<Lorenz> map(Lorenz{}, State(0.0, 0.0, 1.0), 27.0, section_options(method, rtol, atol));
  std::ifstream f(in);
  if (!f) throw tapdyn::IoError("cannot read " + in);
  std::vector<State> starts;
  double a = 0, b = 0, c = 0;
  while (f >> a >> b >> c) starts.emplace_back(a, b, c);
  std::vector<Row> rows;
  const auto t0 = clk::now();
  for (const auto& p : starts) {
    const tapdyn::flows::Crossing cr = map.next(p, 0.0);
    if (cr.status != tapdyn::Status::ok) {
      std::fprintf(stderr, "flows_bench: no image of (%g, %g, %g)\n", p(0), p(1), p(2));
      return 1;
    }
    rows.push_back({cr.time, cr.state});
  }
  const double s = seconds_since(t0);
  write_rows(out, rows);
  std::printf("images %zu seconds %.6f\n", rows.size(), s);
  return 0;
}

int integrate(const std::string& method, double rtol, double atol, double t_end) {
  const auto o = section_options(method, rtol, atol).integrator;
  const auto t0 = clk::now();
  tapdyn::flows::detail::Stepper<Lorenz> s(Lorenz{}, State(1.0, 1.0, 1.0), 0.0, o);
  long long steps = 0;
  while (s.time() < t_end) {
    if (!s.step()) {
      std::fprintf(stderr, "flows_bench: step failed at t = %g\n", s.time());
      return 1;
    }
    ++steps;
  }
  const double sec = seconds_since(t0);
  std::printf("steps %lld seconds %.6f z %.3f\n", steps, sec, s.state()(2));
  return 0;
}

int spectrum(const std::string& method, double rtol, double atol, double time, double interval) {
  tapdyn::flows::FlowLyapunovOptions o;
  o.integrator.method = tapdyn::flows::parse_method(method);
  o.integrator.rtol = rtol;
  o.integrator.atol = atol;
  o.time = time;
  o.transient = transient;
  o.interval = interval;
  o.blocks = 20;
  const auto t0 = clk::now();
  const auto r = tapdyn::flows::flow_lyapunov_spectrum(Lorenz{}, State(1.0, 1.0, 1.0), o);
  const double s = seconds_since(t0);
  if (r.status != tapdyn::Status::ok) {
    std::fprintf(stderr, "flows_bench: spectrum: %s\n", r.message.c_str());
    return 1;
  }
  std::printf("seconds %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.9f\n", s, r.exponents(0), r.exponents(1),
              r.exponents(2), r.standard_errors(0), r.standard_errors(1), r.standard_errors(2),
              r.exponents.sum());
  return 0;
}

double number(const char* s, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || !(v > 0.0)) throw tapdyn::InvalidArgument(std::string(what) + " must be a positive number, got '" + s + "'");
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "section" && argc == 7)
      return section(argv[2], number(argv[3], "RTOL"), number(argv[4], "ATOL"), number(argv[5], "T_END"), argv[6]);
    if (mode == "images" && argc == 7)
      return images(argv[2], number(argv[3], "RTOL"), number(argv[4], "ATOL"), argv[5], argv[6]);
    if (mode == "integrate" && argc == 6)
      return integrate(argv[2], number(argv[3], "RTOL"), number(argv[4], "ATOL"), number(argv[5], "T_END"));
    if (mode == "spectrum" && argc == 7)
      return spectrum(argv[2], number(argv[3], "RTOL"), number(argv[4], "ATOL"), number(argv[5], "TIME"),
                      number(argv[6], "INTERVAL"));
    std::fprintf(stderr,
                 "usage: flows_bench section METHOD RTOL ATOL T_END OUT | images METHOD RTOL ATOL IN OUT | "
                 "integrate METHOD RTOL ATOL T_END | "
                 "spectrum METHOD RTOL ATOL TIME INTERVAL (METHOD: dopri5 or rkf78)\n");
    return 2;
  } catch (const tapdyn::InvalidArgument& e) {
    std::fprintf(stderr, "flows_bench: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flows_bench: %s\n", e.what());
    return 1;
  }
}
