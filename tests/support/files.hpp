// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <unistd.h>

#include "tapdyn/core/table.hpp"

namespace tapdyn::testing {

/// A scratch directory removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() / ("tapdyn_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Lines of a file that do not start with '#'.
inline std::string data_lines(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

/// Runs `run(out, second)` with `out` writing `path` and `second` writing `second_path` (null
/// if that is empty), then commits both; returns what `run` returns.
template <class Run>
auto run_to_files(const std::string& path, const std::string& second_path, Run&& run) {
  AtomicFile out(path);
  std::unique_ptr<AtomicFile> second;
  if (!second_path.empty()) second = std::make_unique<AtomicFile>(second_path);
  const auto commit = [&] {
    out.commit();
    if (second) second->commit();
  };
  if constexpr (std::is_void_v<decltype(run(out, second.get()))>) {
    run(out, second.get());
    commit();
  } else {
    auto r = run(out, second.get());
    commit();
    return r;
  }
}

}  // namespace tapdyn::testing
