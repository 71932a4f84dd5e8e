// SPDX-License-Identifier: MIT
#pragma once
// The last step of a tool: a backend's RunReport shown (stdout: its text; stderr: the files
// written and the failure) and mapped to the exit code.
#include <iostream>
#include <string>

#include "tapdyn/app/report.hpp"
#include "tapdyn/core/cli.hpp"

namespace tapdyn::tools {

inline int finish(const std::string& tool, const app::RunReport& r) {
  std::cout << r.text;
  for (const auto& file : r.written) cli::inform(tool, "wrote " + file);
  if (!r.message.empty()) cli::inform(tool, r.message);
  return r.exit_code() == 0 ? cli::exit_ok : cli::exit_failure;
}

}  // namespace tapdyn::tools
