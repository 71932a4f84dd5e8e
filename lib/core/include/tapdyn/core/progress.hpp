// SPDX-License-Identifier: MIT
#pragma once
/// A progress line with ETA on stderr, shown only when stderr is a terminal.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace tapdyn {

/// Thread-safe progress reporter: `advance(k)` may be called from worker threads; the line
/// is redrawn at most ~5 times a second. Silent when stderr is not a terminal (logs, CI),
/// or when constructed with `enabled = false`.
class Progress {
 public:
  Progress(std::string label, long long total, bool enabled);
  /// Enabled iff stderr is a terminal.
  Progress(std::string label, long long total);
  ~Progress();
  void advance(long long k = 1);
  /// Clears the line (called by the destructor).
  void finish();

 private:
  void draw(long long done);
  std::string label_;
  long long total_;
  bool enabled_;
  std::atomic<long long> done_{0};
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
  bool finished_ = false;
};

}  // namespace tapdyn
