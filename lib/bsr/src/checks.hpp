// SPDX-License-Identifier: MIT
#pragma once
// The BSR solver's one-line rejection of a bad field (private to lib/bsr/src).
#include <string>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bsr::detail {

[[noreturn]] inline void bad(const std::string& field, double value, const std::string& rule) {
  throw InvalidArgument(field + " = " + format_double(value) + "; " + rule);
}

}  // namespace tapdyn::bsr::detail
