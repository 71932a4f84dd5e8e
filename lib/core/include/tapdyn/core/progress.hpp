// SPDX-License-Identifier: MIT
#pragma once
/// Progress of a long run on stderr, with an ETA. The one progress reporter of the project:
/// every run whose length comes from its input makes one and advances it.
///
/// Whether it shows is decided once per process (`set_progress_mode`, from the common flags
/// `--progress` and `--quiet` bound in core/cli): by default only when stderr is a terminal
/// (one line redrawn in place, about 5 times a second); `--progress` forces it, and when
/// stderr is not a terminal (a log file) it writes one plain line every few seconds and a
/// last line with the total time, no carriage returns; `--quiet` silences it. Progress never
/// writes to stdout and never touches a data file, so outputs are the same bytes either way.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <string_view>

namespace tapdyn {

enum class ProgressMode {
  automatic,  ///< shown iff stderr is a terminal
  always,     ///< --progress: shown even into a file or a pipe (plain lines)
  never,      ///< --quiet
};

/// The process-wide mode (set by the command line before a run starts).
void set_progress_mode(ProgressMode mode);
ProgressMode progress_mode();

/// Thread-safe progress reporter. `advance(k)` may be called from any thread and costs an
/// atomic add and a compare when shown (a branch when not): the clock is read only when the
/// count passes the next check point, which is placed about 50 ms of work ahead.
///
/// Only the outermost live Progress shows: a run inside a sweep (a Lyapunov spectrum per grid
/// value) makes its own and stays silent, so a caller never needs to know whether it is nested.
class Progress {
 public:
  /// Shown per the process mode.
  Progress(std::string_view label, long long total);
  /// Shown per the process mode if `wanted`. Not wanted: never shown, and it holds the
  /// display (when free) so that the runs made under it stay silent too (e.g. the sweep that
  /// `continue --plot` draws). A total <= 0 shows nothing and holds nothing.
  Progress(std::string_view label, long long total, bool wanted);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  /// `k` more units done.
  void advance(long long k = 1) {
    if (!enabled_) return;
    const long long done = done_.fetch_add(k, std::memory_order_relaxed) + k;
    if (done >= next_check_.load(std::memory_order_relaxed)) check(done);
  }
  /// The absolute count done so far (for loops that know where they are, e.g. time / dt).
  void update(long long done) {
    if (!enabled_) return;
    done_.store(done, std::memory_order_relaxed);
    if (done >= next_check_.load(std::memory_order_relaxed)) check(done);
  }
  /// Ends the display: clears the terminal line, or writes the last log line.
  /// Called by the destructor.
  void finish();
  bool shown() const { return enabled_; }

 private:
  void check(long long done);
  void draw(long long done, double elapsed);
  std::string label_;
  long long total_;
  bool enabled_ = false;
  bool terminal_ = false;  ///< redraw one line in place (else: plain lines, log mode)
  bool owner_ = false;     ///< holds the process's one display slot
  std::atomic<long long> done_{0};
  std::atomic<long long> next_check_{0};
  std::chrono::steady_clock::time_point start_, last_draw_, last_check_;
  std::mutex mutex_;
  long long checked_done_ = 0;  ///< count at the last check (under mutex_)
  double stride_ = 1;           ///< units between checks (under mutex_)
  bool finished_ = false;
};

}  // namespace tapdyn
