// SPDX-License-Identifier: MIT
// Thread placement (tapdyn/core/placement.hpp): the rules for pinning and that a pin is
// undone. The speed effect is measured in docs/performance.md, not here.
#include <catch2/catch.hpp>

#include <sched.h>

#include <cstdlib>
#include <set>
#include <thread>

#include "tapdyn/core/placement.hpp"

namespace {
cpu_set_t affinity() {
  cpu_set_t s;
  CPU_ZERO(&s);
  REQUIRE(sched_getaffinity(0, sizeof s, &s) == 0);
  return s;
}
int allowed_count() {
  const cpu_set_t s = affinity();
  return CPU_COUNT(&s);
}
int first_allowed() {
  const cpu_set_t s = affinity();
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &s)) return c;
  return -1;
}
/// Sets an environment variable for one scope.
struct ScopedEnv {
  const char* name;
  ScopedEnv(const char* n, const char* v) : name(n) { ::setenv(n, v, 1); }
  ~ScopedEnv() { ::unsetenv(name); }
};
}  // namespace

TEST_CASE("a CpuPin pins the thread to its CPU and restores the previous affinity", "[unit]") {
  const int cpu = first_allowed();
  REQUIRE(cpu >= 0);
  // In a thread of its own, so the test runner's affinity is never touched.
  std::thread([cpu] {
    const cpu_set_t before = affinity();
    {
      const tapdyn::CpuPin pin(tapdyn::CpuPlacement({cpu}), 0);
      CHECK(pin.pinned());
      const cpu_set_t now = affinity();
      CHECK(CPU_COUNT(&now) == 1);
      CHECK(CPU_ISSET(cpu, &now));
      CHECK(sched_getcpu() == cpu);  // sched_setaffinity migrates before it returns
    }
    const cpu_set_t after = affinity();
    CHECK(CPU_EQUAL(&before, &after));
    // Team members without a CPU in the placement are left alone.
    const tapdyn::CpuPin none(tapdyn::CpuPlacement({cpu}), 1);
    CHECK_FALSE(none.pinned());
    const cpu_set_t same = affinity();
    CHECK(CPU_EQUAL(&before, &same));
  }).join();
}

TEST_CASE("threads are pinned only when they fill the CPUs the process may use", "[unit]") {
  const int n = allowed_count();
  CHECK(tapdyn::CpuPlacement::for_team(1).empty());      // one thread: nothing to place
  CHECK(tapdyn::CpuPlacement::for_team(n + 1).empty());  // oversubscribed: the scheduler decides
  if (n >= 3) CHECK(tapdyn::CpuPlacement::for_team(n - 1).empty());  // leaves CPUs to other jobs
  if (n < 2) return;  // a one-CPU machine never pins; the rest needs two CPUs
  const auto p = tapdyn::CpuPlacement::for_team(n);
  REQUIRE(static_cast<int>(p.cpus().size()) == n);
  const cpu_set_t allowed = affinity();
  std::set<int> distinct;
  for (int c : p.cpus()) {
    CHECK(CPU_ISSET(c, &allowed));
    distinct.insert(c);
  }
  CHECK(static_cast<int>(distinct.size()) == n);  // one CPU each
  CHECK(p.cpu(n) == -1);
  {
    const ScopedEnv env("TAPDYN_PIN", "0");  // the user's opt-out
    CHECK(tapdyn::CpuPlacement::for_team(n).empty());
  }
  {
    const ScopedEnv env("OMP_PROC_BIND", "close");  // the user placed OpenMP's threads
    CHECK(tapdyn::CpuPlacement::for_team(n).empty());
  }
  {
    const ScopedEnv env("OMP_PLACES", "cores");
    CHECK(tapdyn::CpuPlacement::for_team(n).empty());
  }
}
