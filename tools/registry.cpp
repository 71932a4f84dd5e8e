// SPDX-License-Identifier: MIT
// The subcommand registry (subcommands.hpp), apart from main() so that the flag fuzzer
// (fuzz/fuzz_flags.cpp) links every subcommand without the program's main.
#include <algorithm>
#include <vector>

#include "subcommands.hpp"

namespace tapdyn::tools {

namespace {
std::vector<SubcommandEntry>& registry() {
  static std::vector<SubcommandEntry> r;
  return r;
}
}  // namespace

Registration::Registration(std::string_view name, int order, AddSubcommand add) {
  auto& r = registry();
  r.push_back({name, order, add});
  std::stable_sort(r.begin(), r.end(), [](const SubcommandEntry& a, const SubcommandEntry& b) { return a.order < b.order; });
}

std::span<const SubcommandEntry> registered_subcommands() { return registry(); }

}  // namespace tapdyn::tools
