// SPDX-License-Identifier: MIT
// The distributed ordered engine (see mpi_engine.hpp) and the MPI session. Compiled with or
// without MPI (TAPDYN_WITH_MPI); without it there is one rank and the engine runs the
// manager and its local worker only (used by --resume).
#include "mpi_engine.hpp"

#ifdef TAPDYN_WITH_MPI
#include <mpi.h>
#endif
#include <omp.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <algorithm>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/progress.hpp"

namespace tapdyn::app {

namespace {
int g_rank = 0, g_size = 1;
[[maybe_unused]] bool g_mpi = false;  // MPI_Init was called
bool g_released = false;      // rank 0: workers were sent their stop; worker: the engine ran
bool g_abandoned = false;     // the job is being torn down (a rank died): skip MPI_Finalize
volatile std::sig_atomic_t g_signal = 0;
distributed::Stats g_stats;

#ifdef TAPDYN_WITH_MPI
extern "C" void on_signal(int s) { g_signal = s; }
#endif

enum Tag : int { tag_ready = 1, tag_result = 2, tag_fail = 3, tag_work = 4, tag_stop = 5, tag_gone = 6 };

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (const char* s = std::getenv(v); s != nullptr && *s != '\0') return true;
  }
  return false;
}

#ifdef TAPDYN_WITH_MPI
void send_bytes(int to, int tag, std::string_view bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw Error("MPI message over 2 GiB; use a larger grid split");
  // MPI_Send takes a non-const buffer in old signatures; Open MPI 4 takes const void*.
  if (MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS)
    g_signal = -1;  // a peer is gone: handled like SIGTERM
}
void send_ints(const std::int64_t* v, int n, int to, int tag) {
  if (MPI_Send(v, n, MPI_INT64_T, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS) g_signal = -1;
}
/// Waits for a message (polling with short sleeps: Open MPI's blocking receive spins a core
/// that the compute threads need). Returns false if a signal arrived first.
bool probe(int from, MPI_Status& st, bool wait) {
  int flag = 0;
  for (;;) {
    if (MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) != MPI_SUCCESS) {
      g_signal = -1;  // a peer is gone (MPI_ERRORS_RETURN): handled like SIGTERM
      return false;
    }
    if (flag) return true;
    if (!wait || g_signal != 0) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}
std::string recv_bytes(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_BYTE, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  if (MPI_Recv(s.data(), n, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
      MPI_SUCCESS)
    g_signal = -1;
  return s;
}
#endif

std::string fmt3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// Test hook (docs/scaling.md): TAPDYN_FAULT=kill:RANK:K or throw:RANK:K makes that rank die
/// (SIGKILL) or throw when it is handed its K-th chunk (counted from 1 on that rank).
void maybe_fault() {
  static std::atomic<long long> handed{0};
  const long long chunk = ++handed;
  const char* f = std::getenv("TAPDYN_FAULT");
  if (f == nullptr || *f == '\0') return;
  char kind[8] = {};
  int r = -1;
  long long c = -1;
  if (std::sscanf(f, "%7[a-z]:%d:%lld", kind, &r, &c) != 3 || r != g_rank || c != chunk) return;
  if (std::strcmp(kind, "kill") == 0) std::raise(SIGKILL);
  if (std::strcmp(kind, "throw") == 0) throw Error("injected fault (TAPDYN_FAULT)");
}
}  // namespace

namespace distributed {

Session::Session(int* argc, char*** argv) {
#ifdef TAPDYN_WITH_MPI
  if (!launched_by_mpirun()) return;
  int provided = 0;
  // Only the main thread of rank 0 (the manager) and of the workers calls MPI.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_mpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  // A failed call returns (a dead peer), so rank 0 can say what was lost instead of aborting.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (g_size > 1) {
    // Each rank owns the CPUs mpirun gave it; tapdyn's own pinning assumes a whole machine.
    ::setenv("TAPDYN_PIN", "0", 1);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    // Workers report through rank 0 (one line per error, not one per rank).
    if (g_rank > 0 && std::getenv("TAPDYN_MPI_VERBOSE") == nullptr) (void)std::freopen("/dev/null", "w", stderr);
  }
#else
  (void)argc;
  (void)argv;
  (void)launched_by_mpirun;
#endif
}

Session::~Session() {
#ifdef TAPDYN_WITH_MPI
  if (g_mpi && !g_abandoned) {
    g_mpi = false;
    MPI_Finalize();
  }
#endif
}

int Session::finish(int code) {
#ifdef TAPDYN_WITH_MPI
  if (!g_mpi) return code;
  if (g_abandoned) {
    std::fflush(nullptr);
    std::_Exit(code);  // a rank is gone: MPI_Finalize could wait for it forever
  }
  if (g_size > 1 && !g_released) {
    if (g_rank == 0) {
      // The run ended before the engine (bad input, unwritable output): release the workers.
      const std::int64_t c = code == 0 ? 1 : code;
      for (int r = 1; r < g_size; ++r)
        MPI_Send(&c, 1, MPI_INT64_T, r, tag_stop, MPI_COMM_WORLD);
    } else {
      const std::int64_t c = code;
      MPI_Send(&c, 1, MPI_INT64_T, 0, tag_gone, MPI_COMM_WORLD);
    }
    g_released = true;
  }
  g_mpi = false;
  MPI_Finalize();
#endif
  return code;
}

bool built_with_mpi() {
#ifdef TAPDYN_WITH_MPI
  return true;
#else
  return false;
#endif
}
int rank() { return g_rank; }
int size() { return g_size; }

std::string checkpoint_dir(const std::string& output) {
  if (output.empty() || output == "-") return {};
  std::error_code ec;
  const auto st = std::filesystem::status(output, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) return {};  // a device
  return output + ".chunks";
}

void remove_checkpoint(const std::string& dir) {
  if (dir.empty() || g_rank != 0) return;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

std::string Stats::summary() const {
  std::ostringstream s;
  s << ranks << (ranks == 1 ? " rank" : " ranks") << " x " << threads << (threads == 1 ? " thread" : " threads") << ", "
    << chunks << " chunks of " << chunk_positions << " positions (" << resumed << " resumed), rank 0 held <= "
    << max_held << " unwritten chunks (window " << window << "), busy max/mean "
    << fmt3(mean_busy > 0 ? max_busy / mean_busy : 1.0) << " (" << fmt3(max_busy) << " s / " << fmt3(mean_busy)
    << " s), wall " << fmt3(wall) << " s";
  return s.str();
}
const Stats& last_stats() { return g_stats; }

std::string without_resume(const std::string& command_line) {
  std::string s = command_line;
  for (std::size_t p = s.find(" --resume"); p != std::string::npos; p = s.find(" --resume", p)) {
    const std::size_t e = p + 9;
    if (e == s.size() || s[e] == ' ') s.erase(p, 9);
    else p = e;
  }
  return s;
}

}  // namespace distributed

namespace detail {

void PayloadWriter::put(std::int64_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
void PayloadWriter::put(std::string_view s) {
  put(static_cast<std::int64_t>(s.size()));
  bytes.append(s);
}
std::int64_t PayloadReader::get_int() {
  if (at + sizeof(std::int64_t) > bytes.size()) throw Error("corrupt chunk payload (truncated integer)");
  std::int64_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  at += sizeof v;
  return v;
}
std::string_view PayloadReader::get_string() {
  const std::int64_t n = get_int();
  if (n < 0 || at + static_cast<std::size_t>(n) > bytes.size()) throw Error("corrupt chunk payload (truncated string)");
  const std::string_view s = bytes.substr(at, static_cast<std::size_t>(n));
  at += static_cast<std::size_t>(n);
  return s;
}

std::uint64_t fnv1a(std::string_view s, std::uint64_t h) {
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

bool use_distributed(const distributed::Options& o) { return g_size > 1 || o.resume; }

long long chunk_positions(long long n, int threads) { return std::max<long long>(std::max(1, threads), n / 512); }

long long chunk_window(int ranks) {
  if (const char* w = std::getenv("TAPDYN_MPI_WINDOW"); w != nullptr && *w != '\0') {
    const long long v = std::atoll(w);
    if (v >= 1) return v;  // test hook (docs/scaling.md); invalid values fall back to the default
  }
  return std::max<long long>(64, 4LL * ranks);
}

namespace {

/// The checkpoint of finished chunks: DIR/manifest (a header line with the fingerprint of
/// the run, then one line "chunk I BYTES FNV1A" per finished chunk) and DIR/chunk-I.
class Checkpoint {
 public:
  Checkpoint(std::string dir, std::string header) : dir_(std::move(dir)), header_(std::move(header)) {}
  bool enabled() const { return !dir_.empty(); }
  /// Starts a fresh checkpoint (refuses to overwrite one unless resuming) or opens one: returns
  /// the indices of its chunks that pass verification (their payloads stay on disk until
  /// load(), so a resumed run does not hold the finished part of the output in memory).
  std::set<long long> open(bool resume, long long n_chunks) {
    std::set<long long> loaded;
    if (!enabled()) {
      if (resume) throw InvalidArgument("--resume needs an output file (its checkpoint is OUTPUT.chunks); got stdout");
      return loaded;
    }
    namespace fs = std::filesystem;
    const fs::path manifest = fs::path(dir_) / "manifest";
    if (fs::exists(dir_)) {
      if (!resume) {
        throw InvalidArgument("checkpoint '" + dir_ + "' of an interrupted run exists; add --resume to complete it, "
                              "or remove it to start again");
      }
      std::ifstream in(manifest);
      std::string first;
      if (!std::getline(in, first) || first != header_) {
        throw InvalidArgument("--resume: checkpoint '" + dir_ + "' was made by a different command, grid or thread count " +
                              "(manifest '" + first + "', this run '" + header_ + "'); remove it or rerun its command");
      }
      std::string word;
      long long i = 0, bytes = 0;
      std::string sum;
      long long bad = 0;
      while (in >> word >> i >> bytes >> sum) {
        if (word != "chunk" || i < 0 || i >= n_chunks) {
          ++bad;
          continue;
        }
        std::string payload;
        if (!read_verified(i, bytes, sum, payload)) {
          ++bad;  // recomputed
          continue;
        }
        loaded.insert(i);
        sums_[i] = {bytes, sum};
      }
      if (bad > 0)
        std::cerr << "tapdyn: resume: " << bad << " checkpointed chunk(s) failed verification; recomputing them\n";
      manifest_.open(manifest, std::ios::app);
    } else {
      fs::create_directories(dir_);
      manifest_.open(manifest);
      manifest_ << header_ << '\n';
    }
    if (!manifest_) throw IoError("cannot write checkpoint manifest in '" + dir_ + "'");
    manifest_.flush();
    return loaded;
  }
  /// The payload of resumed chunk i, read again and verified against the manifest.
  std::string load(long long i) const {
    const auto it = sums_.find(i);
    std::string payload;
    if (it == sums_.end() || !read_verified(i, it->second.first, it->second.second, payload))
      throw IoError("checkpoint chunk " + std::to_string(i) + " in '" + dir_ + "' changed during the run");
    return payload;
  }
  void save(long long i, std::string_view payload) {
    if (!enabled()) return;
    namespace fs = std::filesystem;
    const fs::path p = fs::path(dir_) / ("chunk-" + std::to_string(i));
    const fs::path tmp = p.string() + ".tmp";
    {
      std::ofstream f(tmp, std::ios::binary);
      f.write(payload.data(), static_cast<std::streamsize>(payload.size()));
      if (!f) throw IoError("cannot write checkpoint chunk '" + tmp.string() + "'");
    }
    fs::rename(tmp, p);
    manifest_ << "chunk " << i << ' ' << payload.size() << ' ' << hex(fnv1a(payload)) << '\n';
    manifest_.flush();
  }

 private:
  bool read_verified(long long i, long long bytes, const std::string& sum, std::string& payload) const {
    std::ifstream f(std::filesystem::path(dir_) / ("chunk-" + std::to_string(i)), std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    payload = ss.str();
    return f && static_cast<long long>(payload.size()) == bytes && hex(fnv1a(payload)) == sum;
  }
  std::string dir_, header_;
  std::ofstream manifest_;
  std::map<long long, std::pair<long long, std::string>> sums_;  ///< resumed chunks: bytes and checksum
};

struct Failure {
  long long chunk = LLONG_MAX;
  std::string message;
};

std::string chunk_words(const DistributedRun& run, long long i, long long cs) {
  const long long a = run.begin + i * cs, b = std::min(run.end, a + cs) - 1;
  return "chunk " + std::to_string(i) + " (grid positions " + std::to_string(a) + ".." + std::to_string(b) + ")";
}

#ifdef TAPDYN_WITH_MPI
/// A worker rank: asks for chunks, computes them, sends them back, until told to stop.
void work(const ChunkCompute& compute) {
  g_released = true;
  MPI_Send(nullptr, 0, MPI_BYTE, 0, tag_ready, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status st;
    if (!probe(0, st, true)) {  // SIGTERM: the job is being stopped
      g_abandoned = true;
      std::_Exit(1);
    }
    // tag_work: chunk index and its positions [a, b) (the manager's chunk size rules, whatever
    // this rank's thread count); tag_stop: the exit code (0: done).
    std::int64_t v[3] = {0, 0, 0};
    int got = 0;
    MPI_Get_count(&st, MPI_INT64_T, &got);
    MPI_Recv(v, 3, MPI_INT64_T, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == tag_stop) {
      if (v[0] != 0) {  // the run failed (rank 0 says why): leave with its code
        MPI_Finalize();
        g_mpi = false;
        std::_Exit(static_cast<int>(v[0]));
      }
      return;
    }
    const long long i = v[0], a = v[1], b = v[2];
    (void)got;
    const double t0 = now_s();
    PayloadWriter w;
    try {
      maybe_fault();
      const std::string payload = compute(a, b);
      w.put(static_cast<std::int64_t>(i));
      w.put(static_cast<std::int64_t>((now_s() - t0) * 1e9));
      w.bytes += payload;
      send_bytes(0, tag_result, w.bytes);
    } catch (const std::exception& e) {
      w.put(static_cast<std::int64_t>(i));
      w.put(std::string_view(e.what()));
      send_bytes(0, tag_fail, w.bytes);
    }
  }
}
#endif

/// Rank 0: hands out chunks (to the workers and to its own local worker thread), collects
/// them, checkpoints them, emits them in order.
void manage(const DistributedRun& run, const distributed::Options& o, const ChunkCompute& compute,
            const ChunkEmit& emit) {
  const double wall0 = now_s();
  const long long n = run.end - run.begin, cs = chunk_positions(n, run.threads);
  const long long n_chunks = (n + cs - 1) / cs;
  Checkpoint cp(o.checkpoint, "tapdyn-checkpoint 1 " + run.what + " fingerprint " + hex(fnv1a(run.identity)) +
                                  " positions " + std::to_string(run.begin) + ".." + std::to_string(run.end) +
                                  " chunk " + std::to_string(cs));
  const std::set<long long> on_disk = cp.open(o.resume, n_chunks);
  const long long resumed = static_cast<long long>(on_disk.size());
  std::vector<char> taken(static_cast<std::size_t>(n_chunks), 0);
  for (const long long i : on_disk) taken[static_cast<std::size_t>(i)] = 1;
  // Finished chunks not yet written (computed ones in memory; resumed ones stay on disk).
  std::map<long long, std::string> ready;
  const long long window = chunk_window(g_size);
  std::size_t max_held = 0;
  std::atomic<long long> emitted{0};  // chunks written (the manager writes it, take() reads it)

  std::mutex mu;  // guards next, taken, failure, local results, local_chunk
  long long next = 0;
  Failure failure;
  std::deque<std::pair<long long, std::string>> local_done;
  long long local_chunk = -1;
  bool local_finished = false;
  double local_busy = 0;
  std::vector<std::tuple<long long, int, double>> local_trace;
  // The next chunk to compute: -1 when there is none left (or the run failed), -2 when it is
  // `window` or more chunks ahead of the next one to write (ask again after a write): rank 0
  // never holds more than `window` finished chunks in memory, whatever the imbalance.
  auto take = [&]() -> long long {  // caller holds mu
    if (failure.chunk != LLONG_MAX) return -1;
    while (next < n_chunks && taken[static_cast<std::size_t>(next)]) ++next;
    if (next >= n_chunks) return -1;
    if (next >= emitted.load() + window) return -2;
    taken[static_cast<std::size_t>(next)] = 1;
    return next++;
  };
  auto fail = [&](long long i, const std::string& msg) {  // caller holds mu
    if (i < failure.chunk) failure = {i, msg};
  };

  // With the fault hook set (tests), rank 0 starts computing only once every worker asked for
  // work, so a worker's K-th chunk exists however late it started.
  std::atomic<int> n_ready{0};
  const bool hold = std::getenv("TAPDYN_FAULT") != nullptr;
  std::thread local([&] {
    while (hold && n_ready.load() < g_size - 1 && g_signal == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    for (;;) {
      long long i;
      {
        std::lock_guard<std::mutex> lk(mu);
        i = take();
        local_chunk = i;
        if (i == -1) {
          local_finished = true;
          return;
        }
      }
      if (i == -2) {  // the window is full: wait for the manager to write
        if (g_signal != 0) {
          std::lock_guard<std::mutex> lk(mu);
          local_finished = true;
          return;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      const long long a = run.begin + i * cs, b = std::min(run.end, a + cs);
      const double t0 = now_s();
      try {
        maybe_fault();
        std::string p = compute(a, b);
        std::lock_guard<std::mutex> lk(mu);
        local_busy += now_s() - t0;
        local_trace.emplace_back(i, 0, now_s() - t0);
        local_done.emplace_back(i, std::move(p));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lk(mu);
        local_busy += now_s() - t0;
        fail(i, chunk_words(run, i, cs) + " on rank 0: " + e.what());
      }
    }
  });

  // Chunks handed to each worker and not yet returned. A worker holds up to `depth` of them: it
  // computes one while the next waits in its receive queue, so it never idles for the round trip
  // to rank 0 (measured: 2 ranks on 2 cores lost ~5 % to it with one chunk at a time).
  [[maybe_unused]] constexpr int depth = 2;  // (used only with MPI)
  std::vector<std::vector<long long>> in_flight(static_cast<std::size_t>(g_size));
  [[maybe_unused]] const auto returned = [&](std::size_t r, long long i) {
    auto& v = in_flight[r];
    v.erase(std::remove(v.begin(), v.end(), i), v.end());
  };
  std::vector<char> stopped(static_cast<std::size_t>(g_size), 0);
  std::vector<double> busy(static_cast<std::size_t>(g_size), 0.0);
  // TAPDYN_MPI_TRACE=FILE: one line "chunk rank seconds" per computed chunk (docs/scaling.md's cost distribution).
  std::vector<std::tuple<long long, int, double>> trace;
  int n_stopped = 1;  // rank 0 itself
  std::string interrupted;
  std::vector<int> waiting;  // worker ranks that asked for work while the window was full

  // Rank 0's progress: chunks finished on any rank (a resumed run counts only the new ones).
  Progress progress(run.what + " (" + std::to_string(g_size) + (g_size == 1 ? " rank)" : " ranks)"), n_chunks - resumed);
  auto store = [&](long long i, std::string p) {
    cp.save(i, p);
    ready.emplace(i, std::move(p));
    max_held = std::max(max_held, ready.size());
    progress.advance();
  };
  auto emit_ready = [&] {
    bool ok;
    {
      std::lock_guard<std::mutex> lk(mu);
      ok = failure.chunk == LLONG_MAX;
    }
    while (ok) {
      const long long e = emitted.load();
      if (auto it = ready.find(e); it != ready.end()) {
        emit(it->second);
        ready.erase(it);
      } else if (on_disk.count(e) != 0) {
        emit(cp.load(e));
      } else {
        break;
      }
      emitted.store(e + 1);
    }
  };

  try {
    for (;;) {
      bool idle = true;
#ifdef TAPDYN_WITH_MPI
      MPI_Status st;
      while (g_size > 1 && probe(MPI_ANY_SOURCE, st, false)) {
        idle = false;
        const int r = st.MPI_SOURCE;
        const auto ur = static_cast<std::size_t>(r);
        const std::string msg = recv_bytes(st);
        PayloadReader rd{msg};
        bool wants_work = true;
        if (st.MPI_TAG == tag_ready) {
          ++n_ready;
          for (int k = 1; k < depth; ++k) waiting.push_back(r);  // the first of `depth` slots below
        }
        if (st.MPI_TAG == tag_result) {
          const long long i = rd.get_int();
          const double t = static_cast<double>(rd.get_int()) * 1e-9;
          busy[ur] += t;
          trace.emplace_back(i, r, t);
          returned(ur, i);
          store(i, msg.substr(rd.at));
        } else if (st.MPI_TAG == tag_fail) {
          const long long i = rd.get_int();
          returned(ur, i);
          std::lock_guard<std::mutex> lk(mu);
          fail(i, chunk_words(run, i, cs) + " on rank " + std::to_string(r) + ": " + std::string(rd.get_string()));
        } else if (st.MPI_TAG == tag_gone) {
          std::lock_guard<std::mutex> lk(mu);
          ++n_ready;
          fail(-1, "rank " + std::to_string(r) + " ended before the run started (exit " +
                       std::to_string(msg.size() >= 8 ? rd.get_int() : -1) + "); run it alone to see its message");
          stopped[ur] = 1;
          ++n_stopped;
          wants_work = false;
        }
        if (wants_work && !stopped[ur]) waiting.push_back(r);
      }
      emit_ready();  // frees window space for the ranks waiting for work
      // Hand out work to the ranks that asked for it (or tell them to stop).
      std::vector<int> still;
      for (const int r : waiting) {
        const auto ur = static_cast<std::size_t>(r);
        long long i;
        bool failed;
        {
          std::lock_guard<std::mutex> lk(mu);
          i = take();
          failed = failure.chunk != LLONG_MAX;
        }
        if (i >= 0) {
          const std::int64_t a = run.begin + i * cs;
          const std::int64_t v[3] = {i, a, std::min<std::int64_t>(run.end, a + cs)};
          send_ints(v, 3, r, tag_work);
          in_flight[ur].push_back(i);
        } else if (i == -2) {
          still.push_back(r);
        } else if (!stopped[ur]) {  // (a rank's second slot may find it stopped already)
          // Queued behind the chunks it still holds (MPI keeps the order of one sender's messages).
          const std::int64_t v = failed ? 1 : 0;
          send_ints(&v, 1, r, tag_stop);
          stopped[ur] = 1;
          ++n_stopped;
        }
      }
      waiting.swap(still);
#endif
      std::deque<std::pair<long long, std::string>> mine;
      bool local_over;
      bool failed;
      {
        std::lock_guard<std::mutex> lk(mu);
        mine.swap(local_done);
        local_over = local_finished;
        failed = failure.chunk != LLONG_MAX;
      }
      for (auto& [i, p] : mine) {
        idle = false;
        store(i, std::move(p));
      }
      emit_ready();
      // Done when every rank is told to stop and has returned what it held (a worker's result
      // after its stop is still received: it would block in its send otherwise).
      const bool all_returned =
          std::all_of(in_flight.begin(), in_flight.end(), [](const std::vector<long long>& v) { return v.empty(); });
      if (n_stopped == g_size && all_returned && local_over && mine.empty()) {
        if (failed || emitted == n_chunks) break;
      }
      if (g_signal != 0) {
        std::string lost;
        {
          std::lock_guard<std::mutex> lk(mu);
          if (local_chunk >= 0) lost += "\n  " + chunk_words(run, local_chunk, cs) + " on rank 0";
        }
        for (int r = 1; r < g_size; ++r)
          for (const long long i : in_flight[static_cast<std::size_t>(r)])
            lost += "\n  " + chunk_words(run, i, cs) + " on rank " + std::to_string(r);
        const long long saved = emitted + static_cast<long long>(ready.size());
        interrupted = run.what + " interrupted (" +
                      (g_signal < 0 ? std::string("MPI error") : "signal " + std::to_string(g_signal)) +
                      ": a rank died or the job was stopped); chunks lost in flight:" + (lost.empty() ? " none" : lost) +
                      "\n  " + std::to_string(saved) + " of " + std::to_string(n_chunks) + " chunks finished" +
                      (cp.enabled() ? ", checkpointed in '" + o.checkpoint + "'; rerun the same command with --resume"
                                    : " (no checkpoint: output is stdout)");
        std::cerr << "tapdyn " << interrupted << '\n' << std::flush;
        g_abandoned = true;
        {
          std::lock_guard<std::mutex> lk(mu);
          fail(-1, "interrupted");
        }
        break;
      }
      // Idle: nothing arrived. Workers hold a queued chunk each (depth 2), so answering within a
      // millisecond costs them nothing, while waking 5000 times a second took CPU from the
      // compute thread that shares rank 0's core.
      if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lk(mu);
      fail(-1, "manager error");
    }
    g_abandoned = g_size > 1;  // workers may still be waiting
    local.join();
    throw;
  }
  local.join();
  g_released = true;
  if (!interrupted.empty()) throw Error("interrupted; " + std::to_string(emitted) + " chunks written before it");
  if (failure.chunk != LLONG_MAX) {
    throw Error(failure.message + (cp.enabled() ? " (finished chunks are checkpointed in '" + o.checkpoint +
                                                      "'; --resume reuses them)"
                                                : ""));
  }
  busy[0] = local_busy;
  if (const char* tf = std::getenv("TAPDYN_MPI_TRACE"); tf != nullptr && *tf != '\0') {
    trace.insert(trace.end(), local_trace.begin(), local_trace.end());
    std::sort(trace.begin(), trace.end());
    std::ofstream f(tf);
    f << "# chunk rank seconds (" << cs << " positions per chunk)\n";
    for (const auto& [i, r, t] : trace) f << i << ' ' << r << ' ' << t << '\n';
  }
  distributed::Stats s;
  s.used = true;
  s.ranks = g_size;
  s.threads = run.threads;
  s.chunks = n_chunks;
  s.chunk_positions = cs;
  s.resumed = resumed;
  s.window = window;
  s.max_held = static_cast<long long>(max_held);
  s.wall = now_s() - wall0;
  double sum = 0;
  for (const double b : busy) {
    s.max_busy = std::max(s.max_busy, b);
    sum += b;
  }
  s.mean_busy = sum / g_size;
  g_stats = s;
}

}  // namespace

void run_distributed(const DistributedRun& run, const distributed::Options& o, const ChunkCompute& compute,
                     const ChunkEmit& emit) {
  if (run.begin >= run.end) return;
#ifdef TAPDYN_WITH_MPI
  if (g_rank > 0) {
    work(compute);
    return;
  }
#endif
  manage(run, o, compute, emit);
}

}  // namespace detail
}  // namespace tapdyn::app
