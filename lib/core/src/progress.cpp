// SPDX-License-Identifier: MIT
#include "tapdyn/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tapdyn {

namespace {
std::atomic<ProgressMode> g_mode{ProgressMode::automatic};
/// True while a shown Progress exists (nested ones stay silent).
std::atomic<bool> g_display_taken{false};

using Clock = std::chrono::steady_clock;
/// Redraw period of the terminal line.
constexpr auto terminal_period = std::chrono::milliseconds(200);
/// Period of the plain lines written into a log (--progress, stderr not a terminal).
constexpr auto log_period = std::chrono::seconds(5);
/// Work between two clock reads, as time: the next check point is placed this far ahead at
/// the measured rate.
constexpr double check_seconds = 0.05;
}  // namespace

void set_progress_mode(ProgressMode mode) { g_mode.store(mode); }
ProgressMode progress_mode() { return g_mode.load(); }

Progress::Progress(std::string_view label, long long total) : Progress(label, total, true) {}

Progress::Progress(std::string_view label, long long total, bool wanted) : total_(total) {
  // Cheap when not shown (a run nested in a sweep constructs one per grid value): no system
  // call unless the display is free; whether stderr is a terminal is asked once per process.
  const ProgressMode mode = progress_mode();
  if (total <= 0 || mode == ProgressMode::never || g_display_taken.load(std::memory_order_relaxed)) return;
  static const bool tty = ::isatty(STDERR_FILENO) == 1;
  if (!wanted || !(mode == ProgressMode::always || tty)) {
    // Not shown; an unwanted one still holds the display, so the runs it makes stay silent.
    if (!wanted) {
      bool expected = false;
      owner_ = g_display_taken.compare_exchange_strong(expected, true);
    }
    return;
  }
  bool expected = false;
  const bool want = g_display_taken.compare_exchange_strong(expected, true);
  if (!want) return;
  enabled_ = owner_ = true;
  terminal_ = tty;
  label_ = std::string(label);
  start_ = last_draw_ = last_check_ = Clock::now();
  next_check_.store(1, std::memory_order_relaxed);
  if (!terminal_) {  // a log gets a first line at once: the run's size
    std::fprintf(stderr, "%s: 0/%lld\n", label_.c_str(), total_);
    std::fflush(stderr);
  }
}

Progress::~Progress() {
  finish();
  if (owner_ && !enabled_) g_display_taken.store(false);  // a silent holder
}

void Progress::check(long long done) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;  // another thread is checking
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_check_).count();
  // Rate since the last check; the next check point goes ~check_seconds of work ahead, the
  // stride at most doubling from one check to the next (the first rates are noisy).
  const double rate = since > 0 ? static_cast<double>(std::max(1LL, done - checked_done_)) / since : 1.0;
  stride_ = std::clamp(rate * check_seconds, 1.0, 2.0 * stride_);
  next_check_.store(done + static_cast<long long>(stride_), std::memory_order_relaxed);
  last_check_ = now;
  checked_done_ = done;
  if (now - last_draw_ < (terminal_ ? Clock::duration(terminal_period) : Clock::duration(log_period))) return;
  last_draw_ = now;
  draw(done, std::chrono::duration<double>(now - start_).count());
}

void Progress::draw(long long done, double elapsed) {
  const double frac = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "%s%s: %5.1f%% (%lld/%lld)  elapsed %.0f s  ETA %.0f s%s", terminal_ ? "\r" : "",
               label_.c_str(), 100.0 * frac, done, total_, elapsed, eta, terminal_ ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K");
  } else {
    const long long done = done_.load(std::memory_order_relaxed);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    std::fprintf(stderr, "%s: %s %lld/%lld in %.1f s\n", label_.c_str(), done >= total_ ? "done" : "stopped at",
                 std::min(done, total_), total_, elapsed);
  }
  std::fflush(stderr);
  if (owner_) g_display_taken.store(false);
}

}  // namespace tapdyn
