// SPDX-License-Identifier: MIT
#pragma once
/// What a subcommand's backend returns to its tool: the status (the tool maps it to the exit
/// code), the message of a failure, the text for stdout and the files written.
#include <string>
#include <vector>

#include "tapdyn/core/status.hpp"

namespace tapdyn::app {

struct RunReport {
  Status status = Status::ok;        ///< ok: exit 0; anything else: exit 1 (bad input throws: exit 2)
  std::string message;               ///< why the run failed (empty when ok)
  std::string text;                  ///< the summary for stdout
  std::vector<std::string> written;  ///< the paths written, data files first, then pictures
  bool check_failed = false;         ///< the run worked but a check on it failed (invariants: FAIL)
  /// 0 when the run worked and passed, 1 otherwise (cli::exit_ok / cli::exit_failure).
  int exit_code() const { return status == Status::ok && !check_failed ? 0 : 1; }
};

}  // namespace tapdyn::app
