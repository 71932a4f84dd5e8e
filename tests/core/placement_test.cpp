// SPDX-License-Identifier: MIT
// Thread placement (tapdyn/core/placement.hpp): the rules for pinning and that a pin is
// undone. The speed effect is measured in docs/performance.md, not here.
#include <catch2/catch.hpp>

#include "tapdyn/core/placement.hpp"

#if defined(__linux__)
#include <sched.h>

#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <thread>

namespace {
bool read_affinity(cpu_set_t& s) {
  CPU_ZERO(&s);
  return sched_getaffinity(0, sizeof s, &s) == 0;
}
cpu_set_t affinity() {
  cpu_set_t s;
  REQUIRE(read_affinity(s));
  return s;
}
int first_allowed() {
  const cpu_set_t s = affinity();
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &s)) return c;
  return -1;
}
/// Sets (or, with nullptr, removes) an environment variable for one scope and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};
}  // namespace

TEST_CASE("a CpuPin pins the thread to its CPU and restores the previous affinity", "[unit]") {
  const int cpu = first_allowed();
  REQUIRE(cpu >= 0);
  // In a thread of its own, so the test runner's affinity is never touched; the thread only
  // records what it sees and the assertions run here (Catch2 assertions are not thread-safe).
  struct Seen {
    bool ok = true, pinned = false, none_pinned = true;
    int count_inside = 0, cpu_inside = -1;
    bool mask_is_cpu = false, restored = false, untouched = false;
  } seen;
  std::thread([cpu, &seen] {
    cpu_set_t before, now, after, same;
    seen.ok = read_affinity(before);
    {
      const tapdyn::CpuPin pin(tapdyn::CpuPlacement({cpu}), 0);
      seen.pinned = pin.pinned();
      seen.ok = seen.ok && read_affinity(now);
      seen.count_inside = CPU_COUNT(&now);
      seen.mask_is_cpu = CPU_ISSET(cpu, &now);
      seen.cpu_inside = sched_getcpu();  // sched_setaffinity migrates before it returns
    }
    seen.ok = seen.ok && read_affinity(after);
    seen.restored = CPU_EQUAL(&before, &after);
    // Team members without a CPU in the placement are left alone.
    const tapdyn::CpuPin none(tapdyn::CpuPlacement({cpu}), 1);
    seen.none_pinned = none.pinned();
    seen.ok = seen.ok && read_affinity(same);
    seen.untouched = CPU_EQUAL(&before, &same);
  }).join();
  REQUIRE(seen.ok);
  CHECK(seen.pinned);
  CHECK(seen.count_inside == 1);
  CHECK(seen.mask_is_cpu);
  CHECK(seen.cpu_inside == cpu);
  CHECK(seen.restored);
  CHECK_FALSE(seen.none_pinned);
  CHECK(seen.untouched);
}

TEST_CASE("threads are pinned only when they fill the CPUs the process may use", "[unit]") {
  // Whatever the environment of the test run, the rules are checked from a clean one.
  const ScopedEnv e1("TAPDYN_PIN", nullptr), e2("OMP_PROC_BIND", nullptr), e3("OMP_PLACES", nullptr),
      e4("GOMP_CPU_AFFINITY", nullptr), e5("KMP_AFFINITY", nullptr);
  const cpu_set_t allowed = affinity();
  const int n = CPU_COUNT(&allowed);
  CHECK(tapdyn::CpuPlacement::for_team(1).empty());      // one thread: nothing to place
  CHECK(tapdyn::CpuPlacement::for_team(n + 1).empty());  // oversubscribed: the scheduler decides
  if (n >= 3) CHECK(tapdyn::CpuPlacement::for_team(n - 1).empty());  // leaves CPUs to other jobs
  if (n < 2) return;  // a one-CPU machine never pins; the rest needs two CPUs
  const auto p = tapdyn::CpuPlacement::for_team(n);
  REQUIRE(static_cast<int>(p.cpus().size()) == n);
  std::set<int> distinct;
  for (int c : p.cpus()) {
    CHECK(CPU_ISSET(c, &allowed));
    distinct.insert(c);
  }
  CHECK(static_cast<int>(distinct.size()) == n);  // one CPU each
  CHECK(p.cpu(n) == -1);
  for (const char* var : {"OMP_PROC_BIND", "OMP_PLACES", "GOMP_CPU_AFFINITY", "KMP_AFFINITY"}) {
    const ScopedEnv env(var, "0-1");  // the user placed OpenMP's threads
    CAPTURE(var);
    CHECK(tapdyn::CpuPlacement::for_team(n).empty());
  }
  {
    const ScopedEnv env("TAPDYN_PIN", "0");  // the user's opt-out
    CHECK(tapdyn::CpuPlacement::for_team(n).empty());
  }
  {
    const ScopedEnv env("TAPDYN_PIN", "1");  // any other value keeps the default
    CHECK_FALSE(tapdyn::CpuPlacement::for_team(n).empty());
  }
}
#else
TEST_CASE("off Linux a placement is always empty", "[unit]") {
  CHECK(tapdyn::CpuPlacement::for_team(2).empty());
}
#endif
