// SPDX-License-Identifier: MIT
#define CATCH_CONFIG_RUNNER
#include <gsl/gsl_errno.h>

#include "support/catch.hpp"

int main(int argc, char* argv[]) {
  gsl_set_error_handler_off();  // as in tapdyn's main: GSL codes are checked, never aborted on
  return Catch::Session().run(argc, argv);
}
