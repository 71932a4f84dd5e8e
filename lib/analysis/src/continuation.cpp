// SPDX-License-Identifier: MIT
#include "tapdyn/analysis/continuation.hpp"

#include <cmath>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::analysis {

std::string_view to_string(EventType e) {
  switch (e) {
    case EventType::fold: return "LP";
    case EventType::flip: return "PD";
    case EventType::neimark_sacker: return "NS";
    case EventType::border_collision: return "BC";
  }
  return "?";
}

void validate(const ContinuationOptions& o) {
  auto fail = [](const std::string& field, const std::string& v, const std::string& rule) {
    throw InvalidArgument("ContinuationOptions::" + field + " = " + v + "; must be " + rule);
  };
  if (o.period < 1) fail("period", std::to_string(o.period), ">= 1");
  if (!(o.step > 0) || !std::isfinite(o.step)) fail("step", format_double(o.step), "finite and > 0");
  if (!(o.min_step > 0) || o.min_step > o.step) fail("min_step", format_double(o.min_step), "> 0 and <= step");
  if (!(o.max_step >= o.step) || !std::isfinite(o.max_step)) fail("max_step", format_double(o.max_step), ">= step");
  if (o.max_points < 2) fail("max_points", std::to_string(o.max_points), ">= 2");
  if (o.newton_iterations < 2) fail("newton_iterations", std::to_string(o.newton_iterations), ">= 2");
  if (!(o.tolerance > 0)) fail("tolerance", format_double(o.tolerance), "> 0");
  if (!(o.locate_tolerance > 0)) fail("locate_tolerance", format_double(o.locate_tolerance), "> 0");
  if (o.direction != 1 && o.direction != -1) fail("direction", std::to_string(o.direction), "+1 or -1");
  if (o.max_period != 0 && o.max_period < o.period)
    fail("max_period", std::to_string(o.max_period), "0 (no branch switching) or >= period");
}

}  // namespace tapdyn::analysis
