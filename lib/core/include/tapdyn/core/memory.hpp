// SPDX-License-Identifier: MIT
#pragma once
/// The memory budget of a run: every run whose allocations grow with an input (records, points,
/// cells, spheres) estimates what it will hold and calls require_memory() before it starts, so
/// that an absurd count is one line naming the flag or key (exit 2), not std::bad_alloc later.
/// The limit is --max-memory (set_memory_limit) or else what the machine gives the process:
/// MemAvailable of /proc/meminfo, and the address-space limit (ulimit -v) if lower.
#include <string>
#include <string_view>

namespace tapdyn {

/// Parses a byte count: a non-negative number with an optional suffix K, M, G or T (powers of
/// 1024; "KB", "KiB" and lower case accepted), e.g. "512M", "1.5G", "4000000". Throws
/// InvalidArgument naming `what` otherwise.
double parse_bytes(std::string_view text, std::string_view what);

/// "1.5 GiB", "12 MiB", "800 B": a byte count for messages (three significant digits).
std::string format_bytes(double bytes);

/// The limit the next require_memory() checks against, with where it comes from.
struct MemoryLimit {
  double bytes = 0.0;  ///< 0: unknown (no check)
  std::string source;  ///< e.g. "--max-memory", "MemAvailable in /proc/meminfo"
};

/// Sets an explicit limit (--max-memory); 0 returns to the machine's limit.
void set_memory_limit(double bytes);
/// The explicit limit if set, else min(MemAvailable, RLIMIT_AS headroom); bytes = 0 if unknown.
MemoryLimit memory_limit();

/// Throws InvalidArgument "<what>: the run needs about <estimate> of memory; the limit is
/// <limit> (<source>); ..." if `estimate_bytes` exceeds the limit (or is not finite).
/// `what` names the input that drives the estimate, e.g. "--record = 9e+15".
void require_memory(double estimate_bytes, const std::string& what);

/// Bytes a std::vector of `n` elements of `element_bytes` each holds (its heap block), and of
/// `n` separately allocated blocks of `block_bytes` (malloc's 16-byte header and alignment).
inline double vector_bytes(double n, double element_bytes) { return n * element_bytes; }
inline double heap_blocks_bytes(double n, double block_bytes) {
  const double rounded = 16.0 * static_cast<double>(static_cast<long long>((block_bytes + 8.0 + 15.0) / 16.0));
  return n * (rounded < 32.0 ? 32.0 : rounded);
}

}  // namespace tapdyn
