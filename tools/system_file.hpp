// SPDX-License-Identifier: MIT
#pragma once
/// The equation-file loader of the command line (lib/usersys): installed once in main() as
/// tapdyn::set_system_file_loader, so --system-file FILE / --system file:FILE (core's shared
/// system flags) and `tapdyn systems file:FILE` read, compile (or interpret) and register it.
#include <string>

namespace tapdyn::tools {

/// Reads `path`, builds its evaluator (compiled and cached, or the interpreter: the
/// backend follows TAPDYN_USERSYS_BACKEND, docs/user-systems.md), registers it in
/// SystemRegistry and returns the registered name. The same file twice: one registration.
/// One line on stderr says how it was built. Throws InvalidArgument (file:line:column) or IoError.
std::string load_system_file_for_cli(const std::string& path);

}  // namespace tapdyn::tools
