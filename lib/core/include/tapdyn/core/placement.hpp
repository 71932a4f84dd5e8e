// SPDX-License-Identifier: MIT
#pragma once
/// Thread placement for parallel sweeps.
///
/// When a sweep runs as many threads as there are CPUs the process may use, the Linux
/// scheduler still starts OpenMP's worker threads on the CPU of the thread that created them
/// and moves them only at its next load balance; on a virtual machine whose idle CPUs take
/// milliseconds to wake, that costs a few per cent of a sub-second sweep (measured in
/// docs/performance.md). A `CpuPlacement` then gives each thread of the team its own CPU for
/// the duration of a parallel region, the calling thread keeping the CPU it is on; `CpuPin`
/// applies it to one thread and restores that thread's previous affinity when it goes out of
/// scope. With fewer threads than CPUs nothing is pinned (other jobs may want the rest), nor
/// when the user has chosen a placement for OpenMP (OMP_PROC_BIND, OMP_PLACES, GOMP_CPU_AFFINITY
/// or KMP_AFFINITY set) or set TAPDYN_PIN=0. Off Linux, a placement is always empty.
#include <cstddef>
#include <utility>
#include <vector>

namespace tapdyn {

class CpuPlacement {
 public:
  CpuPlacement() = default;
  /// Placement for a team of `threads` threads started by the calling thread, following the
  /// rules above; empty when threads are not to be pinned.
  static CpuPlacement for_team(int threads);
  /// Placement on an explicit list of CPUs (thread k gets cpus[k]); for tests.
  explicit CpuPlacement(std::vector<int> cpus) : cpus_(std::move(cpus)) {}
  bool empty() const { return cpus_.empty(); }
  /// The CPU of team member `k`, or -1 when there is none.
  int cpu(int k) const { return k >= 0 && k < static_cast<int>(cpus_.size()) ? cpus_[static_cast<std::size_t>(k)] : -1; }
  const std::vector<int>& cpus() const { return cpus_; }

 private:
  std::vector<int> cpus_;
};

/// Pins the calling thread to `placement.cpu(k)` (nothing if that is -1 or the system call
/// fails: placement is an optimisation, never an error) and restores its affinity on exit.
class CpuPin {
 public:
  CpuPin(const CpuPlacement& placement, int k);
  ~CpuPin();
  CpuPin(const CpuPin&) = delete;
  CpuPin& operator=(const CpuPin&) = delete;
  bool pinned() const { return pinned_; }

 private:
  bool pinned_ = false;
  alignas(8) unsigned char saved_[128] = {};  // the previous cpu_set_t (1024 CPUs)
};

}  // namespace tapdyn
