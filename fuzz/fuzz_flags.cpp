// SPDX-License-Identifier: MIT
// libFuzzer target: the flag parser. The input is a command line, one argument per line (the
// first is the subcommand); every registered subcommand's CLI11 app is built as in main() and
// the line is parsed, never run. Refusals are CLI::Error or tapdyn::Error; anything else
// (another exception, a crash, a sanitizer report) is a defect.
#include <cstdint>
#include <string>
#include <vector>

#include "subcommands.hpp"
#include "tapdyn/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words{"tapdyn"};
  std::string w;
  for (std::size_t i = 0; i < size; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\n') {
      words.push_back(w);
      w.clear();
    } else {
      w += ch;
    }
  }
  if (!w.empty()) words.push_back(w);
  // A system file names a path: reading arbitrary files is not the parser under test.
  for (const auto& x : words)
    if (x.find("file") != std::string::npos) return 0;
  std::vector<char*> argv;
  for (auto& x : words) argv.push_back(x.data());
  CLI::App app{"tapdyn"};
  app.require_subcommand(1);
  std::vector<tapdyn::cli::Subcommand> subs;
  for (const auto& e : tapdyn::tools::registered_subcommands()) subs.push_back(e.add(app));
  for (auto& s : subs) tapdyn::cli::add_common_flags(*s.app);
  try {
    tapdyn::cli::check_arguments(static_cast<int>(argv.size()), argv.data());  // as run_main does
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
  } catch (const tapdyn::Error&) {
  }
  return 0;
}
