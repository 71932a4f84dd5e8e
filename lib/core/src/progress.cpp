// SPDX-License-Identifier: MIT
#include "tapdyn/core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace tapdyn {

Progress::Progress(std::string label, long long total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && total > 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::Progress(std::string label, long long total)
    : Progress(std::move(label), total, ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { finish(); }

void Progress::advance(long long k) {
  const long long done = done_.fetch_add(k) + k;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  if (now - last_ < std::chrono::milliseconds(200) && done < total_) return;
  last_ = now;
  draw(done);
}

void Progress::draw(long long done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "\r%s: %5.1f%% (%lld/%lld)  elapsed %.0f s  ETA %.0f s   ", label_.c_str(),
               100.0 * frac, done, total_, elapsed, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
}

}  // namespace tapdyn
