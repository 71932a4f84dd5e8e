// SPDX-License-Identifier: MIT
#pragma once
/// Runs over several processes (MPI, when tapdyn is built with TAPDYN_WITH_MPI and launched by
/// mpirun): the process session, who this rank is, the resume/checkpoint options of a grid run
/// and the statistics of the last distributed run. Without MPI (or run without mpirun) the
/// process is rank 0 of 1 and grid runs take their single-process path, unchanged.
#include <string>

namespace tapdyn::app::distributed {

/// The MPI session of the process. MPI is initialised only when the process was started by
/// mpirun/srun (Open MPI or PMIx environment variables); otherwise it does nothing. finish()
/// ends it: on rank 0 it releases workers still waiting for work (they exit with the same
/// code), on a worker it tells rank 0 it left; then MPI_Finalize. Returns `code`.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int finish(int code);
};

bool built_with_mpi();
int rank();  ///< 0 without MPI
int size();  ///< 1 without MPI
inline bool is_worker() { return rank() > 0; }

/// How a grid run is distributed and checkpointed. Nothing here changes the numbers.
struct Options {
  bool resume = false;     ///< complete an interrupted run from its checkpoint (--resume)
  std::string checkpoint;  ///< checkpoint directory ("": none; see checkpoint_dir)
};

/// The checkpoint directory of an output path: OUTPUT.chunks, or "" for stdout ("-").
std::string checkpoint_dir(const std::string& output);
/// Removes a checkpoint directory after its output was committed (no-op for "").
void remove_checkpoint(const std::string& dir);

/// What the last distributed run did (rank 0): ranks, chunks, busy times (s) per rank.
struct Stats {
  bool used = false;
  int ranks = 1, threads = 1;
  long long chunks = 0, chunk_positions = 0, resumed = 0;
  long long window = 0;    ///< chunks handed out at most this far ahead of the next one written
  long long max_held = 0;  ///< most finished, unwritten chunks rank 0 held in memory (<= window)
  double max_busy = 0, mean_busy = 0, wall = 0;
  /// One line for the run summary on stderr, e.g. "2 ranks x 1 thread, 650 chunks of 2
  /// positions (0 resumed), rank 0 held <= 3 unwritten chunks (window 64), busy max/mean 1.02
  /// (12.1 s / 11.9 s), wall 12.3 s".
  std::string summary() const;
};
const Stats& last_stats();

/// The command line with a `--resume` word removed, so the file a resumed run writes has the
/// same provenance (and bytes) as the uninterrupted run's.
std::string without_resume(const std::string& command_line);

}  // namespace tapdyn::app::distributed
