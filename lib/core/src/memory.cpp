// SPDX-License-Identifier: MIT
#include "tapdyn/core/memory.hpp"

#include <sys/resource.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn {

namespace {
double g_limit = 0.0;  // --max-memory; 0: the machine's

/// MemAvailable (bytes) from /proc/meminfo; 0 if unreadable.
double mem_available() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("MemAvailable:", 0) == 0) return std::strtod(line.c_str() + 13, nullptr) * 1024.0;  // kB
  return 0.0;
}

/// Address space still free under RLIMIT_AS (ulimit -v), in bytes; 0 if unlimited or unknown.
double address_space_headroom() {
  struct rlimit rl {};
  if (::getrlimit(RLIMIT_AS, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return 0.0;
  double used = 0.0;  // VmSize: the address space mapped now
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmSize:", 0) == 0) used = std::strtod(line.c_str() + 7, nullptr) * 1024.0;
  const double headroom = static_cast<double>(rl.rlim_cur) - used;
  return headroom > 1.0 ? headroom : 1.0;
}
}  // namespace

double parse_bytes(std::string_view text, std::string_view what) {
  const std::string s(text);
  const auto bad = [&] {
    throw InvalidArgument(std::string(what) + " = '" + s +
                          "'; must be a byte count such as 4000000, 512M or 1.5G (suffixes K, M, G, T: powers of 1024)");
  };
  std::size_t end = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &end);
  } catch (const std::exception&) {
    bad();
  }
  std::string suffix = s.substr(end);
  for (char& c : suffix) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (suffix == "B" || suffix.empty()) {
  } else {
    if (suffix.size() == 3 && suffix.substr(1) == "IB") suffix.resize(1);
    if (suffix.size() == 2 && suffix[1] == 'B') suffix.resize(1);
    if (suffix == "K") v *= 1024.0;
    else if (suffix == "M") v *= 1024.0 * 1024.0;
    else if (suffix == "G") v *= 1024.0 * 1024.0 * 1024.0;
    else if (suffix == "T") v *= 1024.0 * 1024.0 * 1024.0 * 1024.0;
    else bad();
  }
  if (!std::isfinite(v) || !(v >= 1.0)) bad();
  return v;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[48];
  if (u == 0) std::snprintf(buf, sizeof buf, "%.0f B", bytes);
  else std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

void set_memory_limit(double bytes) { g_limit = bytes; }

MemoryLimit memory_limit() {
  if (g_limit > 0.0) return {g_limit, "--max-memory"};
  MemoryLimit m{mem_available(), "MemAvailable in /proc/meminfo"};
  const double as = address_space_headroom();
  if (as > 0.0 && (m.bytes == 0.0 || as < m.bytes)) m = {as, "the address-space limit, ulimit -v"};
  return m;
}

void require_memory(double estimate_bytes, const std::string& what) {
  const MemoryLimit lim = memory_limit();
  if (std::isfinite(estimate_bytes) && (lim.bytes == 0.0 || estimate_bytes <= lim.bytes)) return;
  const std::string need = std::isfinite(estimate_bytes) ? format_bytes(estimate_bytes) : std::string("more than can be counted");
  throw InvalidArgument(what + ": the run needs about " + need + " of memory; the limit is " +
                        (lim.bytes > 0.0 ? format_bytes(lim.bytes) : std::string("unknown")) + " (" + lim.source +
                        "); reduce it, or set the limit with --max-memory");
}

}  // namespace tapdyn
