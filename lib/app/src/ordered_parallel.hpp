// SPDX-License-Identifier: MIT
#pragma once
// The engine of every parallel run over a grid (map sweeps, scans, flow sweeps, simulated
// columns): positions computed on OpenMP threads in any order, written in grid order, so the
// output is byte-identical for any thread count. Private to lib/app.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <exception>
#include <vector>

#include "tapdyn/core/placement.hpp"

namespace tapdyn::app::detail {

/// The output of one position: the payload (rows, tallies: whatever compute fills and emit
/// writes; it must have `clear()`) and its completion flag. Cache-line aligned so that
/// threads filling neighbouring slots do not share a line (false sharing doubled the user
/// time of output-heavy sweeps).
template <class Payload>
struct alignas(64) OrderedSlot : Payload {
  std::atomic<bool> done{false};
};

/// OpenMP threads to use: `requested`, or the runtime's default when 0.
inline int nthreads(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

/// Runs compute(k, slot) for k in [begin, end) on `nt` OpenMP threads (dynamic schedule)
/// and emit(slot) for every k in increasing order, so the output does not depend on the
/// thread count. Whichever thread finishes a position and finds the writer free emits every
/// finished position in order, so writing overlaps the other threads' computing instead of
/// running after each batch. Positions are processed in windows of `window` slots (bounding
/// memory); slot strings keep their capacity from one window to the next. An exception from
/// compute stops the positions after it (those before it still run), so the exception of the
/// lowest failing position is rethrown after the parallel region, whatever the thread count;
/// one from emit (an I/O error) stops everything.
template <class Payload, class Compute, class Emit>
void ordered_parallel(long long begin, long long end, int nt, Compute&& compute, Emit&& emit) {
  if (begin >= end) return;
  const long long window = std::min(end - begin, std::max<long long>(128, 32LL * nt));
  std::vector<OrderedSlot<Payload>> slots(static_cast<std::size_t>(window));
  omp_lock_t writer;
  omp_init_lock(&writer);
  long long next = begin;  // first position not yet emitted (read and written under `writer`)
  std::exception_ptr error;                      // written under `writer`
  std::atomic<long long> error_at{LLONG_MAX};    // lowest position whose compute threw
  std::atomic<bool> failed{false};
  const CpuPlacement placement = CpuPlacement::for_team(nt);  // one CPU per thread, if they fill the machine
  const auto drain = [&](long long w0, long long w1) {  // caller holds `writer` (or runs alone)
    while (next < w1 && !failed.load(std::memory_order_relaxed)) {
      auto& sl = slots[static_cast<std::size_t>(next - w0)];
      if (!sl.done.load(std::memory_order_acquire)) break;
      try {
        emit(sl);
      } catch (...) {
        if (!error) error = std::current_exception();
        failed.store(true);
        break;
      }
      ++next;
    }
  };
  for (long long w0 = begin; w0 < end && !failed.load(); w0 += window) {
    const long long w1 = std::min(end, w0 + window);
    for (long long k = w0; k < w1; ++k) {
      auto& sl = slots[static_cast<std::size_t>(k - w0)];
      sl.clear();
      sl.done.store(false, std::memory_order_relaxed);
    }
#pragma omp parallel num_threads(nt)
    {
    const CpuPin pin(placement, omp_get_thread_num());
#pragma omp for schedule(dynamic, 1)
    for (long long k = w0; k < w1; ++k) {
      auto& sl = slots[static_cast<std::size_t>(k - w0)];
      if (k < error_at.load()) {
        try {
          compute(k, sl);
        } catch (...) {
          omp_set_lock(&writer);
          if (k < error_at.load()) {
            error = std::current_exception();
            error_at.store(k);
          }
          failed.store(true);
          omp_unset_lock(&writer);
        }
      }
      sl.done.store(true, std::memory_order_release);
      if (omp_test_lock(&writer)) {
        drain(w0, w1);
        omp_unset_lock(&writer);
      }
    }
    }
    drain(w0, w1);  // whatever was finished while the writer was busy
  }
  omp_destroy_lock(&writer);
  if (error) std::rethrow_exception(error);
}

}  // namespace tapdyn::app::detail
