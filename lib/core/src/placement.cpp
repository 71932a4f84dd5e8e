// SPDX-License-Identifier: MIT
#include "tapdyn/core/placement.hpp"

#include <cstdlib>
#include <cstring>
#include <string_view>

#if defined(__linux__)
#include <sched.h>
#endif

namespace tapdyn {

#if defined(__linux__)
static_assert(sizeof(cpu_set_t) <= 128, "CpuPin::saved_ must hold a cpu_set_t");

namespace {
bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0';
}
}  // namespace

CpuPlacement CpuPlacement::for_team(int threads) {
  // The user's own OpenMP placement (standard, libgomp's and LLVM's variables) takes precedence.
  if (threads < 2 || env_set("OMP_PROC_BIND") || env_set("OMP_PLACES") || env_set("GOMP_CPU_AFFINITY") ||
      env_set("KMP_AFFINITY"))
    return {};
  if (const char* v = std::getenv("TAPDYN_PIN"); v != nullptr && std::string_view(v) == "0") return {};
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return {};
  if (CPU_COUNT(&allowed) != threads) return {};  // fewer threads than CPUs: leave them free
  std::vector<int> cpus;
  // The caller keeps the CPU it is on now (read once: a master that migrates between regions is
  // moved back to it). If sched_getcpu fails, thread 0 simply gets the lowest allowed CPU.
  const int here = sched_getcpu();
  if (here >= 0 && CPU_ISSET(here, &allowed)) cpus.push_back(here);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed) && c != here) cpus.push_back(c);
  return CpuPlacement(std::move(cpus));
}

CpuPin::CpuPin(const CpuPlacement& placement, int k) {
  const int cpu = placement.cpu(k);
  if (cpu < 0 || cpu >= CPU_SETSIZE) return;
  cpu_set_t previous;
  CPU_ZERO(&previous);
  if (sched_getaffinity(0, sizeof previous, &previous) != 0) return;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  if (sched_setaffinity(0, sizeof one, &one) != 0) return;
  std::memcpy(saved_, &previous, sizeof previous);
  pinned_ = true;
}

CpuPin::~CpuPin() {
  if (!pinned_) return;
  cpu_set_t previous;
  std::memcpy(&previous, saved_, sizeof previous);
  (void)sched_setaffinity(0, sizeof previous, &previous);
}
#else
CpuPlacement CpuPlacement::for_team(int) { return {}; }
CpuPin::CpuPin(const CpuPlacement&, int) {}
CpuPin::~CpuPin() = default;
#endif

}  // namespace tapdyn
