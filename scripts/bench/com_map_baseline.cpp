// SPDX-License-Identifier: MIT
// Hand-written reference loop for the com-map sweep benchmark (scripts/bench.sh).
//
//   com_map_baseline FROM TO COUNT TRANSIENT RECORD OUTFILE
//
// Does the work of `tapdyn sweep --system com-map --param gamma=FROM:TO:COUNT --transient
// TRANSIENT --record RECORD --threads 1 -o OUTFILE` in plain C++, with no tapdyn code: the
// same grid (ParamRange::value in lib/core/src/spec.cpp), initial condition (θ, v) = (1, 0.5), map (ComMap with
// ρ = 0.9, P = 2π; wrap() of core/wrap.hpp), escape check after every step (max|x_i| > 1e8
// or non-finite, as analysis::check_state), period detection (analysis::detect_period,
// p <= 64, tolerance 1e-7·(1 + |x_n|∞), θ distances modulo P) and the same data rows
// "gamma ic n theta v period" with shortest round-trip doubles (std::to_chars). Only the
// provenance header is left out; a single "# ..." column line is written instead, so the
// data rows (non-'#' lines) can be compared byte for byte with tapdyn's.
//
// The expressions are written in the same order as tapdyn's so that, compiled with the
// same flags, every double is bit-identical (no reassociation; GCC contracts a*b + c into
// an FMA only where the target has one, i.e. not on baseline x86-64).
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>

namespace {

constexpr double rho = 0.9;                      // ComMap::rho default
constexpr double period = 2 * std::numbers::pi;  // ComMap::period default
constexpr double escape_radius = 1e8;            // OrbitOptions::escape_radius
constexpr int max_period = 64;                   // OrbitOptions::max_period
constexpr double period_tolerance = 1e-7;        // OrbitOptions::period_tolerance
constexpr double theta0 = 1.0, v0 = 0.5;         // com-map default initial condition

// core/wrap.hpp: x reduced to [0, period).
inline double wrap(double x, double p) {
  double r = std::fmod(x, p);
  if (r < 0.0) r += p;
  if (r >= p) r = 0.0;
  return r;
}

// |a − b| on a circle of period p.
inline double circle_distance(double a, double b, double p) {
  double d = std::abs(a - b);
  d = std::fmod(d, p);
  return std::min(d, p - d);
}

// ParamRange::value (linear grid): the weighted form (from·(n − i) + to·i)/n, n = count − 1,
// snapped to the shortest decimal within 2 ulp (the fewest significant digits, 1 to 17,
// whose correctly rounded value reads back within 2 ulp); value(count − 1) is `to` exactly.
// std::to_chars with a precision rounds exactly as printf's %.*g does.
double grid_value(double from, double to, long long count, long long i) {
  if (count == 1) return from;
  if (i == count - 1) return to;
  const double n = static_cast<double>(count - 1), k = static_cast<double>(i);
  const double v = (from * (n - k) + to * k) / n;
  const double tol = 2 * (std::nextafter(std::abs(v), INFINITY) - std::abs(v));
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
    double y = 0;
    std::from_chars(buf, r.ptr, y);
    if (std::abs(y - v) <= tol) return y;
  }
  return v;
}

// analysis::detect_period on the recorded (θ, v) pairs.
int detect_period(const double* th, const double* v, long long m) {
  for (int p = 1; p <= max_period && p < m; ++p) {
    bool ok = true;
    for (long long n = 0; n + p < m && ok; ++n) {
      const double scale = 1.0 + std::max(std::abs(th[n]), std::abs(v[n]));
      const double d = std::max(circle_distance(th[n + p], th[n], period), std::abs(v[n + p] - v[n]));
      ok = d <= period_tolerance * scale;
    }
    if (ok) return p;
  }
  return 0;
}

// analysis::check_state: false once the state is non-finite or outside the escape radius.
inline bool inside(double th, double v) {
  const double m = std::max(std::abs(th), std::abs(v));
  return std::isfinite(th) && std::isfinite(v) && m <= escape_radius;
}

inline void append(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}
inline void append(std::string& out, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

double parse_double(const char* s, const char* what) {
  double x = 0;
  const char* end = s + std::strlen(s);
  const auto r = std::from_chars(s, end, x);
  if (r.ec != std::errc{} || r.ptr != end || !std::isfinite(x)) {
    std::fprintf(stderr, "com_map_baseline: %s = '%s' is not a finite number\n", what, s);
    std::exit(2);
  }
  return x;
}

long long parse_count(const char* s, const char* what, long long min) {
  long long x = 0;
  const char* end = s + std::strlen(s);
  const auto r = std::from_chars(s, end, x);
  if (r.ec != std::errc{} || r.ptr != end || x < min) {
    std::fprintf(stderr, "com_map_baseline: %s = '%s'; must be an integer >= %lld\n", what, s, min);
    std::exit(2);
  }
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: com_map_baseline FROM TO COUNT TRANSIENT RECORD OUTFILE\n");
    return 2;
  }
  const double from = parse_double(argv[1], "FROM");
  const double to = parse_double(argv[2], "TO");
  const long long count = parse_count(argv[3], "COUNT", 1);
  const long long transient = parse_count(argv[4], "TRANSIENT", 0);
  const long long record = parse_count(argv[5], "RECORD", 1);
  std::FILE* f = std::fopen(argv[6], "wb");
  if (!f) {
    std::fprintf(stderr, "com_map_baseline: cannot write '%s': %s\n", argv[6], std::strerror(errno));
    return 2;
  }
  std::string out = "# gamma ic n theta v period\n";
  const auto ur = static_cast<std::size_t>(record);
  std::unique_ptr<double[]> th_rec(new double[ur]), v_rec(new double[ur]);
  long long failed = 0;
  for (long long i = 0; i < count; ++i) {
    const double gamma = grid_value(from, to, count, i);
    double th = theta0, v = v0;
    bool ok = inside(th, v);
    const long long total = transient + record;
    for (long long n = 0; n < total && ok; ++n) {
      // ComMap::operator(): θ' = wrap(θ + v, P), v' = ρ v + γ W(θ'), W(s) = cos s on [0, π].
      const double th1 = wrap(th + v, period);
      const double v1 = rho * v + gamma * (th1 <= std::numbers::pi ? std::cos(th1) : 0.0);
      ok = inside(th1, v1);
      if (!ok) break;
      th = th1;
      v = v1;
      if (n >= transient) {
        th_rec[static_cast<std::size_t>(n - transient)] = th;
        v_rec[static_cast<std::size_t>(n - transient)] = v;
      }
    }
    if (!ok) {
      ++failed;
      continue;
    }
    const long long p = detect_period(th_rec.get(), v_rec.get(), record);
    for (long long k = 0; k < record; ++k) {
      append(out, gamma);
      out += " 0 ";
      append(out, transient + 1 + k);
      out += ' ';
      append(out, th_rec[static_cast<std::size_t>(k)]);
      out += ' ';
      append(out, v_rec[static_cast<std::size_t>(k)]);
      out += ' ';
      append(out, p);
      out += '\n';
    }
    if (out.size() > (1u << 20)) {
      std::fwrite(out.data(), 1, out.size(), f);
      out.clear();
    }
  }
  const bool good = std::fwrite(out.data(), 1, out.size(), f) == out.size() && std::fclose(f) == 0;
  if (!good) {
    std::fprintf(stderr, "com_map_baseline: write to '%s' failed\n", argv[6]);
    return 1;
  }
  std::fprintf(stderr, "com_map_baseline: %lld orbits, %lld ok, %lld escaped or non-finite\n", count, count - failed,
               failed);
  return 0;
}
