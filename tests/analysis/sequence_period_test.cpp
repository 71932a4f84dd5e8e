// SPDX-License-Identifier: MIT
// Period detection on measured sequences, against sequences built by hand.
#include <random>

#include "support/catch.hpp"
#include "tapdyn/analysis/sequence_period.hpp"
#include "tapdyn/core/error.hpp"

using tapdyn::analysis::sequence_period;
using tapdyn::analysis::SequencePeriodOptions;

namespace {
std::vector<Eigen::VectorXd> cycle(std::vector<std::vector<double>> pattern, int n, double noise, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < n; ++k) {
    const auto& p = pattern[static_cast<std::size_t>(k) % pattern.size()];
    Eigen::VectorXd x(static_cast<Eigen::Index>(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i) x(static_cast<Eigen::Index>(i)) = p[i] * (1.0 + noise * u(rng));
    out.push_back(x);
  }
  return out;
}
}  // namespace

TEST_CASE("sequence period: hand-built cycles of period 1, 2, 3 and 4, with noise below the tolerance", "[unit]") {
  // The DEM rises: period 1 (0.63 cm), period 2 (0.91/0.47 cm), and two made-up cycles.
  const std::vector<std::vector<std::vector<double>>> patterns{
      {{0.63, 23.5}}, {{0.91, 23.4}, {0.47, 22.0}}, {{1.0, 1.0}, {2.0, 1.0}, {3.0, 1.0}},
      {{1.75, 2.0}, {1.01, 2.0}, {1.75, 3.0}, {1.01, 3.0}}};
  for (std::size_t k = 0; k < patterns.size(); ++k) {
    CAPTURE(k);
    // Noise 1e-4 relative, ten times below the default tolerance 1e-3: the period is found.
    CHECK(sequence_period(cycle(patterns[k], 40, 1e-4, 3)) == static_cast<int>(k + 1));
  }
  // A transient before the cycle does not matter; only the last repeats·p pairs are compared.
  auto seq = cycle({{5.0}, {7.0}, {6.1}, {2.2}}, 4, 0.0, 1);
  const auto tail = cycle({{0.91}, {0.47}}, 20, 0.0, 1);
  seq.insert(seq.end(), tail.begin(), tail.end());
  CHECK(sequence_period(seq) == 2);
}

TEST_CASE("sequence period: noise above the tolerance, aperiodic and short sequences give 0", "[unit]") {
  CHECK(sequence_period(cycle({{0.91}, {0.47}}, 40, 1e-2, 5)) == 0);  // noise 10× the tolerance
  std::vector<Eigen::VectorXd> logistic;
  double x = 0.3;
  for (int n = 0; n < 200; ++n) {  // r = 4: chaotic
    x = 4.0 * x * (1.0 - x);
    logistic.push_back(Eigen::VectorXd::Constant(1, x));
  }
  CHECK(sequence_period(logistic) == 0);
  // Period 2 needs (repeats + 1)·2 = 8 entries.
  CHECK(sequence_period(cycle({{0.91}, {0.47}}, 7, 0.0, 1)) == 0);
  CHECK(sequence_period(cycle({{0.91}, {0.47}}, 8, 0.0, 1)) == 2);
  // Period 5 above max_period 4: none.
  CHECK(sequence_period(cycle({{1.0}, {2.0}, {3.0}, {4.0}, {5.0}}, 60, 0.0, 1), {.max_period = 4}) == 0);
  CHECK_THROWS_AS(sequence_period(logistic, {.tolerance = 0.0}), tapdyn::InvalidArgument);
}
