// SPDX-License-Identifier: MIT
#include "tapdyn/core/status.hpp"

#include <cstdio>
#include <cstdlib>

#include "tapdyn/core/error.hpp"

namespace tapdyn {

std::string_view to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::escaped: return "escaped";
    case Status::non_finite: return "non_finite";
    case Status::not_converged: return "not_converged";
    case Status::not_run: return "not_run";
    case Status::overlap_exceeded: return "overlap_exceeded";
  }
  return "unknown";
}

namespace detail {
void assertion_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "tapdyn: internal error: assertion '%s' failed at %s:%d\n", expr, file, line);
  std::abort();
}
}  // namespace detail

}  // namespace tapdyn
