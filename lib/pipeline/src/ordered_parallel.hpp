// SPDX-License-Identifier: MIT
#pragma once
// The ordered-parallel engine of the sweeps (private to lib/pipeline): positions computed in
// parallel (OpenMP), emitted in order, so outputs do not depend on the thread count.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <exception>
#include <string>
#include <vector>

#include "tapdyn/core/placement.hpp"
#include "tapdyn/core/status.hpp"

namespace tapdyn::pipeline::detail {

struct Tally {
  long long orbits = 0, ok = 0, escaped = 0, non_finite = 0;
  std::string first_failure;
  void add(Status s, const std::string& msg) {
    ++orbits;
    if (s == Status::ok) ++ok;
    else if (s == Status::escaped) ++escaped;
    else ++non_finite;
    if (s != Status::ok && first_failure.empty()) first_failure = msg;
  }
  void merge(const Tally& t) {
    orbits += t.orbits;
    ok += t.ok;
    escaped += t.escaped;
    non_finite += t.non_finite;
    if (first_failure.empty()) first_failure = t.first_failure;
  }
};

/// Output of one grid position: its rows (points file and per-orbit/status table) and the
/// tally of its orbits. Cache-line aligned so that threads filling neighbouring slots do not
/// share a line (false sharing doubled the user time of output-heavy sweeps).
struct alignas(64) Slot {
  std::string rows, orows;
  Tally tally;
  std::atomic<bool> done{false};
};

/// Runs compute(k, slot) for k in [begin, end) on `nt` OpenMP threads (dynamic schedule)
/// and emit(slot) for every k in increasing order, so the output does not depend on the
/// thread count. Whichever thread finishes a position and finds the writer free emits every
/// finished position in order, so writing overlaps the other threads' computing instead of
/// running after each batch. Positions are processed in windows of `window` slots (bounding
/// memory); slot strings keep their capacity from one window to the next. An exception from
/// compute stops the positions after it (those before it still run), so the exception of the
/// lowest failing position is rethrown after the parallel region, whatever the thread count;
/// one from emit (an I/O error) stops everything.
template <class Compute, class Emit>
void ordered_parallel(long long begin, long long end, int nt, Compute&& compute, Emit&& emit) {
  if (begin >= end) return;
  const long long window = std::min(end - begin, std::max<long long>(128, 32LL * nt));
  std::vector<Slot> slots(static_cast<std::size_t>(window));
  omp_lock_t writer;
  omp_init_lock(&writer);
  long long next = begin;  // first position not yet emitted (read and written under `writer`)
  std::exception_ptr error;                      // written under `writer`
  std::atomic<long long> error_at{LLONG_MAX};    // lowest position whose compute threw
  std::atomic<bool> failed{false};
  const CpuPlacement placement = CpuPlacement::for_team(nt);  // one CPU per thread, if they fill the machine
  const auto drain = [&](long long w0, long long w1) {  // caller holds `writer` (or runs alone)
    while (next < w1 && !failed.load(std::memory_order_relaxed)) {
      Slot& sl = slots[static_cast<std::size_t>(next - w0)];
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
      Slot& sl = slots[static_cast<std::size_t>(k - w0)];
      sl.rows.clear();
      sl.orows.clear();
      sl.tally = Tally{};
      sl.done.store(false, std::memory_order_relaxed);
    }
#pragma omp parallel num_threads(nt)
    {
    const CpuPin pin(placement, omp_get_thread_num());
#pragma omp for schedule(dynamic, 1)
    for (long long k = w0; k < w1; ++k) {
      Slot& sl = slots[static_cast<std::size_t>(k - w0)];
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

}  // namespace tapdyn::pipeline::detail
