// SPDX-License-Identifier: MIT
#pragma once
/// Exceptions and the internal assertion macro.
///
/// Caller errors (bad option values, unknown names, wrong dimensions) throw
/// `InvalidArgument`; numerical failures are reported as a `Status` in a result,
/// never thrown. `TAPDYN_ASSERT` guards internal invariants (bugs), active unless NDEBUG.
#include <stdexcept>
#include <string>

namespace tapdyn {

/// Base class of every exception tapdyn throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A caller error: the message names the offending value and the constraint it breaks,
/// e.g. "LyapunovOptions::iterations = -5; must be > 0".
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// An I/O failure (unwritable output path, unreadable input file).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A numerical failure found where a result was to be written (a non-finite value in a data
/// row): the run reports it (exit 1) instead of presenting it as a result.
class NumericalFailure : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void assertion_failed(const char* expr, const char* file, int line);
}  // namespace detail

}  // namespace tapdyn

#ifdef NDEBUG
#define TAPDYN_ASSERT(expr) static_cast<void>(0)
#else
#define TAPDYN_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::tapdyn::detail::assertion_failed(#expr, __FILE__, __LINE__))
#endif
