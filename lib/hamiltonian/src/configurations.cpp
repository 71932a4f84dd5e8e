// SPDX-License-Identifier: MIT
#include "tapdyn/hamiltonian/configurations.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/hamiltonian/integrate.hpp"

namespace tapdyn::hamiltonian {

void validate(const IntegrateOptions& o) {
  if (!std::isfinite(o.dt) || o.dt == 0.0)
    throw InvalidArgument("IntegrateOptions::dt = " + format_double(o.dt) + "; must be finite and non-zero");
  if (o.steps < 1) throw InvalidArgument("IntegrateOptions::steps = " + std::to_string(o.steps) + "; must be >= 1");
  if (o.record_every < 1)
    throw InvalidArgument("IntegrateOptions::record_every = " + std::to_string(o.record_every) + "; must be >= 1");
}

Configuration ngon(int n, double radius, double gamma, double phase) {
  if (n < 1) throw InvalidArgument("ngon: N = " + std::to_string(n) + "; must be >= 1");
  if (!(radius > 0.0)) throw InvalidArgument("ngon: radius = " + format_double(radius) + "; must be > 0");
  Configuration c;
  c.gamma.assign(static_cast<std::size_t>(n), gamma);
  c.z.resize(2 * n);
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2.0 * std::numbers::pi * k / n;
    c.z(2 * k) = radius * std::cos(a);
    c.z(2 * k + 1) = radius * std::sin(a);
  }
  return c;
}

Configuration collapsing_triple() {
  Configuration c;
  c.gamma = {2.0, 2.0, -1.0};
  c.z.resize(6);
  c.z << -1.0, 0.0, 1.0, 0.0, 1.0, std::sqrt(2.0);
  return c;
}

Configuration random_vortices(int n, std::uint64_t seed, double radius) {
  if (n < 1) throw InvalidArgument("random: N = " + std::to_string(n) + "; must be >= 1");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration c;
  c.z.resize(2 * n);
  for (int k = 0; k < n; ++k) c.gamma.push_back(k % 2 == 0 ? 1.0 : -1.0);
  // Minimum separation 0.05 R keeps the first steps of any scheme well resolved; the
  // disc of radius R holds thousands of such points, so the rejection loop terminates.
  const double dmin = 0.05 * radius * std::min(1.0, 10.0 / std::sqrt(static_cast<double>(n)));
  for (int k = 0; k < n; ++k) {
    for (;;) {
      const double x = u(rng), y = u(rng);
      if (x * x + y * y >= 1.0) continue;
      bool ok = true;
      for (int j = 0; j < k && ok; ++j) ok = std::hypot(radius * x - c.z(2 * j), radius * y - c.z(2 * j + 1)) >= dmin;
      if (!ok) continue;
      c.z(2 * k) = radius * x;
      c.z(2 * k + 1) = radius * y;
      break;
    }
  }
  return c;
}

Configuration builtin_configuration(const std::string& spec, std::uint64_t seed) {
  if (spec == "collapse") return collapsing_triple();
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  if (colon != std::string::npos && (kind == "ngon" || kind == "random")) {
    const long long n = parse_integer(spec.substr(colon + 1), "--config " + kind + ":N");
    if (n < 1 || n > 1000000) throw InvalidArgument("--config " + spec + ": N must be in 1..1000000");
    return kind == "ngon" ? ngon(static_cast<int>(n)) : random_vortices(static_cast<int>(n), seed);
  }
  throw InvalidArgument("--config '" + spec + "'; known: ngon:N, random:N, collapse");
}

}  // namespace tapdyn::hamiltonian
