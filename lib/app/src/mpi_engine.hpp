// SPDX-License-Identifier: MIT
#pragma once
// The distributed variant of the ordered engine (ordered_parallel.hpp), private to lib/app:
// grid positions [begin, end) cut into fixed chunks, handed out dynamically by rank 0 (the
// manager) to every rank including itself (a local worker thread), each chunk computed with
// the rank's OpenMP threads and sent back as one serialized payload, emitted by rank 0 in
// chunk order, so the output is the bytes of the single-process run. Finished chunks are
// checkpointed beside the output (OUTPUT.chunks/) and reused by --resume after verification.
// Any grid run (map sweeps, scans, DEM sweeps) uses it through run_distributed with two
// callbacks; it does not know what a payload holds.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "tapdyn/app/distributed.hpp"

namespace tapdyn::app::detail {

/// Serialized payload of positions [first, last) (computed on this rank's threads).
using ChunkCompute = std::function<std::string(long long first, long long last)>;
/// Writes one chunk's payload (rank 0 only, in chunk order).
using ChunkEmit = std::function<void(std::string_view payload)>;

struct DistributedRun {
  long long begin = 0, end = 0;     ///< positions (the shard's slice of the grid)
  std::string identity;             ///< everything that determines the bytes (the file header): the checkpoint's fingerprint
  std::string what;                 ///< "sweep", "scan2d": messages
  std::function<std::string(long long)> where;  ///< a position in words ("grid index 7 (gamma = 0.35)")
  int threads = 1;                  ///< OpenMP threads of each rank (reported)
};

/// True when a run should take the distributed engine: more than one rank, or --resume.
bool use_distributed(const distributed::Options& o);

/// Positions per chunk: n/512 (about 512 chunks per run), at least one per thread of a rank so
/// that a chunk keeps the rank's threads busy. It does not depend on the number of ranks, so a
/// checkpoint can be resumed with any number of ranks (and the same threads per rank).
long long chunk_positions(long long n, int threads);

/// How far ahead of the next chunk to write the manager hands out work: max(64, 4 × ranks)
/// chunks (or TAPDYN_MPI_WINDOW, a test hook). Rank 0 therefore holds at most that many
/// finished, unwritten chunks in memory (about window/512 of the output, as chunks are n/512
/// positions), however uneven the costs; a rank asking for work beyond it waits for a write.
long long chunk_window(int ranks);

/// Runs the distributed engine. On rank 0 emit is called for every chunk in order and the
/// function returns when all are written; a failing position (exception) stops the run and
/// is rethrown on rank 0 as Error naming the chunk, the position and the message. Workers
/// return when rank 0 has no more work (or exit with rank 0's code when the run failed).
void run_distributed(const DistributedRun& run, const distributed::Options& o, const ChunkCompute& compute,
                     const ChunkEmit& emit);

/// Little helpers to serialize payloads.
struct PayloadWriter {
  std::string bytes;
  void put(std::int64_t v);
  void put(std::string_view s);
};
struct PayloadReader {
  std::string_view bytes;
  std::size_t at = 0;
  std::int64_t get_int();
  std::string_view get_string();
};

/// FNV-1a 64-bit hash (checkpoint fingerprints and chunk checksums).
std::uint64_t fnv1a(std::string_view s, std::uint64_t h = 0xcbf29ce484222325ULL);

}  // namespace tapdyn::app::detail
