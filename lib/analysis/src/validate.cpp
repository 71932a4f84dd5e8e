// SPDX-License-Identifier: MIT
#include <cmath>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/analysis/orbit.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::analysis {

namespace {
void require(bool ok, const char* type, const char* field, const std::string& value, const std::string& rule) {
  if (!ok) throw InvalidArgument(std::string(type) + "::" + field + " = " + value + "; must be " + rule);
}
}  // namespace

void validate(const OrbitOptions& o) {
  require(o.transient >= 0, "OrbitOptions", "transient", std::to_string(o.transient), ">= 0");
  require(o.record >= 1, "OrbitOptions", "record", std::to_string(o.record), ">= 1");
  require(o.escape_radius > 0 && std::isfinite(o.escape_radius), "OrbitOptions", "escape_radius",
          format_double(o.escape_radius), "finite and > 0");
  require(o.max_period >= 1, "OrbitOptions", "max_period", std::to_string(o.max_period), ">= 1");
  require(o.period_tolerance > 0 && std::isfinite(o.period_tolerance), "OrbitOptions", "period_tolerance",
          format_double(o.period_tolerance), "finite and > 0");
}

void validate(const LyapunovOptions& o, int dimension) {
  require(o.blocks >= 2, "LyapunovOptions", "blocks", std::to_string(o.blocks), ">= 2");
  require(o.iterations >= o.blocks, "LyapunovOptions", "iterations", std::to_string(o.iterations),
          "at least the number of blocks (" + std::to_string(o.blocks) + ")");
  require(o.transient >= 0, "LyapunovOptions", "transient", std::to_string(o.transient), ">= 0");
  require(o.exponents >= 0 && o.exponents <= dimension, "LyapunovOptions", "exponents",
          std::to_string(o.exponents), "between 0 (all) and the dimension " + std::to_string(dimension));
  require(o.escape_radius > 0 && std::isfinite(o.escape_radius), "LyapunovOptions", "escape_radius",
          format_double(o.escape_radius), "finite and > 0");
}

double kaplan_yorke_dimension(const Eigen::VectorXd& l) {
  double partial = 0.0;
  const int d = static_cast<int>(l.size());
  for (int j = 0; j < d; ++j) {
    if (partial + l(j) < 0.0) {
      return j == 0 ? 0.0 : static_cast<double>(j) + partial / std::abs(l(j));
    }
    partial += l(j);
  }
  return static_cast<double>(d);
}

}  // namespace tapdyn::analysis
