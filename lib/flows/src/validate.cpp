// SPDX-License-Identifier: MIT
#include <cmath>
#include <string>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/flows/lyapunov.hpp"
#include "tapdyn/flows/poincare.hpp"

namespace tapdyn::flows {
namespace {
void require(bool ok, const char* owner, const char* field, double value, const char* constraint) {
  if (!ok)
    throw InvalidArgument(std::string(owner) + "::" + field + " = " + format_double(value) + "; must be " +
                          constraint);
}
}  // namespace

std::string_view to_string(Method m) { return m == Method::dopri5 ? "dopri5" : "rkf78"; }
Method parse_method(std::string_view name) {
  if (name == "dopri5") return Method::dopri5;
  if (name == "rkf78") return Method::rkf78;
  throw InvalidArgument("unknown integrator '" + std::string(name) + "'; known: dopri5, rkf78");
}

std::string_view to_string(Direction d) {
  return d == Direction::positive ? "+" : (d == Direction::negative ? "-" : "both");
}
Direction parse_direction(std::string_view s) {
  if (s == "+" || s == "positive") return Direction::positive;
  if (s == "-" || s == "negative") return Direction::negative;
  if (s == "both" || s == "+-") return Direction::both;
  throw InvalidArgument("unknown direction '" + std::string(s) + "'; known: +, -, both");
}

void validate(const IntegratorOptions& o) {
  require(o.atol > 0.0 && std::isfinite(o.atol), "IntegratorOptions", "atol", o.atol, "> 0");
  require(o.rtol > 0.0 && std::isfinite(o.rtol), "IntegratorOptions", "rtol", o.rtol, "> 0");
  require(o.initial_dt > 0.0 && std::isfinite(o.initial_dt), "IntegratorOptions", "initial_dt", o.initial_dt, "> 0");
  require(o.max_dt >= 0.0 && std::isfinite(o.max_dt), "IntegratorOptions", "max_dt", o.max_dt, ">= 0");
}

void validate(const SectionOptions& o) {
  validate(o.integrator);
  require(o.max_time > 0.0 && std::isfinite(o.max_time), "SectionOptions", "max_time", o.max_time, "> 0");
  require(o.interior_samples >= 0, "SectionOptions", "interior_samples", o.interior_samples, ">= 0");
  require(o.time_tolerance > 0.0, "SectionOptions", "time_tolerance", o.time_tolerance, "> 0");
}

void validate(const FlowLyapunovOptions& o, int dimension) {
  validate(o.integrator);
  require(o.time > 0.0 && std::isfinite(o.time), "FlowLyapunovOptions", "time", o.time, "> 0");
  require(o.transient >= 0.0 && std::isfinite(o.transient), "FlowLyapunovOptions", "transient", o.transient, ">= 0");
  require(o.interval > 0.0 && o.interval <= o.time, "FlowLyapunovOptions", "interval", o.interval, "in (0, time]");
  require(o.exponents >= 0 && o.exponents <= dimension, "FlowLyapunovOptions", "exponents", o.exponents,
          ("in [0, " + std::to_string(dimension) + "]").c_str());
  require(o.blocks >= 2, "FlowLyapunovOptions", "blocks", o.blocks, ">= 2");
  // Each block needs at least one QR interval, and the run is bounded (issue 14: --interval 10
  // with --time 10 ran 20 intervals, 200 time units, and reported 10; --interval 1e-200 gave NaN).
  require(o.time / o.interval >= o.blocks, "FlowLyapunovOptions", "interval", o.interval,
          ("<= time / blocks = " + format_double(o.time / o.blocks)).c_str());
  require(o.time / o.interval <= 1e9 && (o.transient / o.interval) <= 1e9, "FlowLyapunovOptions", "interval", o.interval,
          ">= time / 1e9 and >= transient / 1e9 (at most 1e9 QR intervals)");
  require(o.escape_radius > 0.0, "FlowLyapunovOptions", "escape_radius", o.escape_radius, "> 0");
}

}  // namespace tapdyn::flows
