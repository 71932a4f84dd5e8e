// SPDX-License-Identifier: MIT
#pragma once
/// The one bracketing root finder: GSL's Brent solver, wrapped once.
#include <functional>

namespace tapdyn {

/// A root of `f` in the bracket [a, b] (f(a) and f(b) of opposite signs or zero) by GSL's
/// Brent–Dekker solver (gsl_root_fsolver_brent: inverse quadratic interpolation, secant or
/// bisection; R. P. Brent, Algorithms for Minimization without Derivatives, 1973, ch. 4),
/// stopped when the bracket [lo, hi] passes gsl_root_test_interval(lo, hi, abs_tol, rel_tol),
/// i.e. |hi − lo| < abs_tol + rel_tol·min(|lo|, |hi|). Returns NaN if the bracket is not one,
/// if `f` returns a non-finite value, or after 200 iterations without convergence.
/// GSL and its headers stay in core's source (a private dependency).
double brent_root(const std::function<double(double)>& f, double a, double b, double abs_tol, double rel_tol);

}  // namespace tapdyn
