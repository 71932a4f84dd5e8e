// SPDX-License-Identifier: MIT
#include "tapdyn/core/root.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>

namespace tapdyn {

namespace {
struct Fn {
  const std::function<double(double)>* f;
  bool failed = false;
};
double call(double s, void* p) {
  auto* fn = static_cast<Fn*>(p);
  const double v = (*fn->f)(s);
  if (!std::isfinite(v)) fn->failed = true;
  return v;
}
}  // namespace

double brent_root(const std::function<double(double)>& f, double a, double b, double abs_tol, double rel_tol) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Fn fn{&f};
  gsl_function g{&call, &fn};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (s == nullptr) return nan;
  double root = nan;
  if (gsl_root_fsolver_set(s, &g, a, b) == GSL_SUCCESS) {
    for (int it = 0; it < 200 && !fn.failed; ++it) {
      if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
      const double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
      if (gsl_root_test_interval(lo, hi, abs_tol, rel_tol) == GSL_SUCCESS) {
        root = gsl_root_fsolver_root(s);
        break;
      }
    }
  }
  gsl_root_fsolver_free(s);
  return fn.failed ? nan : root;
}

}  // namespace tapdyn
