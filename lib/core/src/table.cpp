// SPDX-License-Identifier: MIT
#include "tapdyn/core/table.hpp"
#include "tapdyn/core/output_set.hpp"

#include <fcntl.h>
#include <linux/fs.h>
#include <unistd.h>

#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/version.hpp"

namespace tapdyn {

void Provenance::add(std::string key, std::string value) {
  entries.emplace_back(std::move(key), std::move(value));
}
void Provenance::add(std::string key, double value) { add(std::move(key), format_double(value)); }
void Provenance::add(std::string key, long long value) { add(std::move(key), std::to_string(value)); }
void Provenance::note(std::string line) { notes.push_back(std::move(line)); }

std::string Provenance::render() const {
  std::string s = "# tapdyn " + std::string(version) + " (git " + git_hash + ") " + tool + "\n";
  s += "# command: " + command_line + "\n";
  for (const auto& [k, v] : entries) s += "# " + k + " = " + v + "\n";
  for (const auto& n : notes) s += "# " + n + "\n";
  return s;
}

namespace {
bool needs_quotes(std::string_view a) {
  if (a.empty()) return true;
  for (char c : a) {
    const bool safe = std::isalnum(static_cast<unsigned char>(c)) || std::strchr("-_=:,./+@%^", c);
    if (!safe) return true;
  }
  return false;
}
std::string quote(std::string_view a) {
  if (!needs_quotes(a)) return std::string(a);
  std::string q = "'";
  for (char c : a) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}
}  // namespace

std::string shell_join(const std::vector<std::string>& args) {
  std::string s;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) s += ' ';
    s += quote(args[i]);
  }
  return s;
}

std::string shell_join(int argc, const char* const* argv) {
  std::vector<std::string> args(argv, argv + argc);
  if (!args.empty()) args[0] = std::filesystem::path(args[0]).filename().string();
  return shell_join(args);
}

namespace {

/// The temporaries of the AtomicFiles alive in this process, for the signal handler: a fixed
/// table of atomic pointers (lock-free, so reading it is async-signal-safe).
constexpr std::size_t max_live_temporaries = 256;
std::array<std::atomic<const char*>, max_live_temporaries> g_temporaries{};

void register_temporary(const char* path) {
  for (auto& slot : g_temporaries) {
    const char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, path)) return;
  }
  // More than 256 open outputs: the extra ones are not removed on a signal (never seen).
}

void unregister_temporary(const char* path) {
  for (auto& slot : g_temporaries) {
    const char* expected = path;
    if (slot.compare_exchange_strong(expected, nullptr)) return;
  }
}

/// Handlers installed before install_signal_cleanup() (e.g. the MPI engine's, which sets a flag
/// so that the run stops at its next check and reports what was lost).
struct sigaction g_previous[NSIG];

extern "C" void remove_temporaries_and_die(int sig) {
  // A handler that was there first stops the run in its own way (the temporaries then go with
  // the unwinding of their AtomicFiles): hand the signal to it.
  if (sig > 0 && sig < NSIG && (g_previous[sig].sa_flags & SA_SIGINFO) == 0 && g_previous[sig].sa_handler != SIG_DFL &&
      g_previous[sig].sa_handler != SIG_IGN && g_previous[sig].sa_handler != nullptr) {
    g_previous[sig].sa_handler(sig);
    return;
  }
  for (auto& slot : g_temporaries) {
    const char* p = slot.load();
    if (p != nullptr) ::unlink(p);  // async-signal-safe
  }
  // Die of the same signal (the shell then reports 128 + sig: 130 for SIGINT, 143 for SIGTERM).
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// Removes `FILE.tmp.<pid>` files beside `path` whose process no longer exists (a run killed
/// by SIGKILL or a power cut), so the next run writing the same output cleans them up.
void remove_stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string prefix = p.filename().string() + ".tmp.";
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid()) continue;
    if (::kill(pid, 0) == -1 && errno == ESRCH) {
      std::error_code rm;
      fs::remove(it->path(), rm);
    }
  }
}

}  // namespace

void install_signal_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = remove_temporaries_and_die;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, &g_previous[sig]);
}

void check_regular_output(const std::string& path, std::string_view what) {
  if (path == "-") return;
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
      !std::filesystem::is_directory(st))
    throw IoError(std::string(what) + " '" + path +
                  "' is not a regular file (a device, pipe or socket); give a file name, or '-' for stdout");
}

AtomicFile::AtomicFile(Discard) : path_("/dev/null") {
  // Writes go nowhere and commit() does nothing: for processes that compute but do not write
  // (MPI worker ranks). No temporary, no checks: the real output belongs to another process.
  file_ = std::fopen("/dev/null", "wb");
  if (!file_) throw IoError(std::string("cannot open /dev/null: ") + std::strerror(errno));
  discard_ = true;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (is_stdout()) {
    file_ = stdout;
    return;
  }
  if (path_.empty()) throw IoError("output path is empty; give a file name or '-' for stdout");
  // A FIFO would block the run and a device would be written into (or, renamed over, replaced
  // by a plain file): only regular files are outputs.
  check_regular_output(path_, "output file");
  remove_stale_temporaries(path_);
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  constexpr std::size_t buffer_size = std::size_t{1} << 20;
  buffer_ = std::make_unique_for_overwrite<char[]>(buffer_size);  // before fopen: nothing to leak if it throws
  // Registered before the file exists: a signal between fopen and the registration would leave
  // the temporary behind (seen once in the SIGINT test, which kills the run as soon as the file
  // appears); unlinking a name not yet created is harmless.
  register_temporary(tmp_.c_str());
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) {
    const int err = errno;
    unregister_temporary(tmp_.c_str());
    throw IoError("cannot write output file '" + path_ + "': " + std::strerror(err));
  }
  // A 1 MiB buffer: with stdio's default 4 KiB a 13 MB sweep file took 3249 write(2) calls
  // (the hand-written baseline 27), a serial cost inside the sweep's writer. glibc ignores
  // the size unless the buffer is given.
  std::setvbuf(file_, buffer_.get(), _IOFBF, buffer_size);
}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string shard_check_line(long long rows, std::uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return "# shard check: rows = " + std::to_string(rows) + ", fnv1a64 = " + hex + "\n";
}

bool parse_shard_check_line(std::string_view line, long long& rows, std::uint64_t& hash) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  const std::string s(line);
  long long r = 0;
  unsigned long long h = 0;
  int used = 0;
  // Exactly 16 hex digits: a line cut inside the hash is not a check line.
  if (std::sscanf(s.c_str(), "# shard check: rows = %lld, fnv1a64 = %16llx%n", &r, &h, &used) != 2 ||
      used != static_cast<int>(s.size()) || r < 0 || s.size() < 16 ||
      s.find_first_not_of("0123456789abcdef", s.size() - 16) != std::string::npos || s[s.size() - 17] != ' ')
    return false;
  rows = r;
  hash = h;
  return true;
}

void AtomicFile::start_digest() {
  digest_ = true;
  line_has_text_ = false;
  digest_rows_ = 0;
  digest_hash_ = fnv1a_offset;
}

void AtomicFile::finish_digest() {
  if (!digest_) return;
  digest_ = false;
  write(shard_check_line(digest_rows_ + (line_has_text_ ? 1 : 0), digest_hash_));
}

namespace {
/// nan, inf, infinity, nan(...) with an optional sign, already in lower case.
bool non_finite_token(std::string_view t) {
  if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
  return t == "nan" || t == "inf" || t == "infinity" || t.starts_with("nan(");
}
}  // namespace

void AtomicFile::check_finite(std::string_view bytes) {
  constexpr std::size_t longest = 10;  // "-infinity" and "nan(" prefixes fit
  const auto end_token = [&] {
    if (!token_.empty() && non_finite_token(token_)) {
      const std::string where = "row " + std::to_string(data_line_) + ", column " + std::to_string(column_) +
                                " of " + (is_stdout() ? std::string("standard output") : "'" + path_ + "'");
      const std::string value = token_;
      discard();
      throw NumericalFailure("a non-finite value (" + value + ") in " + where +
                             ": a numerical failure, not a result; nothing written");
    }
    token_.clear();
    token_long_ = false;
  };
  const char* p = bytes.data();
  const char* const e = p + bytes.size();
  // Fast path for the bulk of a data file: every non-finite spelling has an 'n', so whole lines
  // without one (and no token pending from the previous chunk) need no scan, only a line count.
  if (token_.empty() && !bytes.empty()) {
    const std::size_t last_nl = bytes.rfind('\n');
    if (last_nl != std::string_view::npos) {
      const std::string_view lines = bytes.substr(0, last_nl + 1);
      if (lines.find_first_of("nN") == std::string_view::npos) {
        const auto newlines = static_cast<long long>(std::count(lines.begin(), lines.end(), '\n'));
        data_line_ += newlines - (line_start_ ? 0 : 1);  // a line begun in the previous chunk was counted
        line_start_ = true;
        token_long_ = false;
        p += last_nl + 1;
      }
    }
  }
  while (p < e) {
    if (line_start_) {
      line_start_ = false;
      ++data_line_;
      column_ = 0;
      comment_line_ = *p == '#';
    }
    if (comment_line_) {  // provenance and headers: skip to the end of the line
      const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(e - p));
      if (!nl) return;
      p = static_cast<const char*>(nl) + 1;
      line_start_ = true;
      continue;
    }
    const char c = *p++;
    if (c == '\n' || c == ' ' || c == '\t' || c == '\r') {
      end_token();
      if (c == '\n') line_start_ = true;
      continue;
    }
    if (token_.empty() && !token_long_) ++column_;
    if (token_long_) continue;
    if (token_.size() == longest) {  // longer than any spelling but "nan(payload)": stop collecting
      token_long_ = true;
      if (!non_finite_token(token_)) token_.clear();
      continue;
    }
    token_ += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
}

void AtomicFile::write(std::string_view bytes) {
  TAPDYN_ASSERT(file_ != nullptr && !done_);
  if (!discard_) check_finite(bytes);
  if (digest_) {
    digest_hash_ = fnv1a(bytes, digest_hash_);
    for (char c : bytes) {
      if (c == '\n') {
        if (line_has_text_) ++digest_rows_;
        line_has_text_ = false;
      } else {
        line_has_text_ = true;
      }
    }
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    const std::string reason = std::strerror(errno);
    discard();
    throw IoError("write to '" + path_ + "' failed: " + reason);
  }
}

namespace {
/// Puts `tmp` in place of `path` atomically: at every instant `path` is the complete old file
/// or the complete new one. An existing `path` is swapped with renameat2(RENAME_EXCHANGE) and
/// the old file (now under `tmp`) removed: ext4 (auto_da_alloc) makes a rename *over* an
/// existing file write the new file's data out first, which cost 4-16 ms of serial time per
/// 13 MB here (docs/performance.md), while the exchange does not. Filesystems without the
/// exchange (EINVAL, ENOSYS) get a plain rename.
/// The guarantee is against interruption and failure of the process; after a power loss the
/// new file's data may be missing, as nothing is synced (docs/formats.md). A `path` that has
/// become a directory is left to rename, which fails on it. If removing the old copy fails,
/// it stays behind as `tmp` (the new file is in place; not treated as an error).
bool replace(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_directory(std::filesystem::symlink_status(path, ec)) &&
      ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_EXCHANGE) == 0) {
    std::remove(tmp.c_str());
    return true;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;  // no file to exchange with, or no support
}
}  // namespace

void AtomicFile::commit() {
  if (done_) return;
  if (!discard_) check_finite("\n");  // a last row without its newline
  done_ = true;
  if (discard_) {
    std::fclose(file_);
    file_ = nullptr;
    return;
  }
  if (is_stdout()) {
    std::fflush(stdout);
    return;
  }
  // No fsync: the rename alone makes FILE appear whole or not at all to every reader, and
  // an interrupted or failed run leaves no FILE. Without it a power loss can leave FILE
  // empty or partial; an fsync would prevent that for ~35 ms per 13 MB (docs/performance.md).
  const bool ok = std::fflush(file_) == 0;
  const int close_rc = std::fclose(file_);
  file_ = nullptr;
  const bool replaced = ok && close_rc == 0 && replace(tmp_, path_);
  const std::string reason = std::strerror(errno);
  unregister_temporary(tmp_.c_str());
  if (!replaced) {
    std::remove(tmp_.c_str());
    throw IoError("cannot finish output file '" + path_ + "': " + reason);
  }
}

void AtomicFile::discard() {
  done_ = true;
  if (is_stdout() || !file_) return;
  if (discard_) {
    std::fclose(file_);
    file_ = nullptr;
    return;
  }
  std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_.c_str());
  unregister_temporary(tmp_.c_str());
}

void check_writable(const std::string& path, std::string_view what) {
  if (path == "-") return;
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (path.empty() || p.filename().empty()) {
    throw IoError(std::string(what) + " '" + path + "': not a file name");
  }
  if (!fs::is_directory(dir, ec)) {
    throw IoError(std::string(what) + " '" + path + "': directory '" + dir.string() + "' does not exist");
  }
  check_regular_output(path, what);
  if (fs::is_directory(p, ec)) {
    throw IoError(std::string(what) + " '" + path + "' is a directory; give a file name");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw IoError(std::string(what) + " '" + path + "': directory '" + dir.string() + "' is not writable");
  }
}

void check_distinct_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  namespace fs = std::filesystem;
  struct Key {
    std::string path;   // absolute, lexically normal
    bool has_id = false;
    dev_t dev = 0;
    ino_t ino = 0;
  };
  auto key = [](const std::string& p) {
    Key k;
    std::error_code ec;
    k.path = fs::absolute(fs::path(p), ec).lexically_normal().string();
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      k.has_id = true;
      k.dev = st.st_dev;
      k.ino = st.st_ino;
    }
    return k;
  };
  auto same = [](const Key& a, const Key& b) {
    return a.path == b.path || (a.has_id && b.has_id && a.dev == b.dev && a.ino == b.ino);
  };
  std::vector<std::pair<Key, const NamedPath*>> seen;
  for (const auto& in : inputs)
    if (!in.path.empty() && in.path != "-") seen.emplace_back(key(in.path), &in);
  const std::size_t n_inputs = seen.size();
  for (const auto& out : outputs) {
    if (out.path.empty() || out.path == "-") continue;
    const Key k = key(out.path);
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (same(k, seen[i].first))
        throw IoError(out.what + " '" + out.path + "' is the same file as " +
                      (i < n_inputs ? "the input " : "") + seen[i].second->what + " '" + seen[i].second->path +
                      "'; give different names");
    seen.emplace_back(k, &out);
  }
}

void check_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;  // the non-throwing overloads: a permission error becomes the IoError below
  fs::path probe = fs::absolute(fs::path(dir), ec);
  if (ec) throw IoError("output directory '" + dir + "': " + ec.message());
  while (!fs::exists(probe, ec) && probe.has_parent_path() && probe != probe.parent_path()) probe = probe.parent_path();
  if (!fs::is_directory(probe, ec)) throw IoError("output directory '" + dir + "': '" + probe.string() + "' is not a directory");
  if (::access(probe.c_str(), W_OK) != 0)
    throw IoError("output directory '" + dir + "': " +
                  (probe == fs::absolute(fs::path(dir), ec) ? std::string("it") : "'" + probe.string() + "'") +
                  " is not writable (" + std::strerror(errno) + ")");
}

std::string table_header(const Provenance& p, const std::vector<std::string>& columns) {
  std::string s = p.render();
  s += "#";
  for (const auto& c : columns) s += " " + c;
  s += "\n";
  return s;
}

void write_table(const std::string& path, const Provenance& p, const std::vector<std::string>& columns,
                 const std::string& body) {
  AtomicFile f(path);
  f.write(table_header(p, columns));
  f.write(body);
  f.commit();
}

TableText read_table_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "': " + std::strerror(errno));
  TableText t;
  std::string line;
  std::ostringstream body;
  bool in_header = true;
  while (std::getline(in, line)) {
    if (in_header && line.rfind("#", 0) == 0) {
      t.header.push_back(line.size() >= 2 ? line.substr(2) : std::string());
      continue;
    }
    in_header = false;
    body << line << '\n';
  }
  if (t.header.empty()) throw InvalidArgument("'" + path + "' has no '#' header; not a tapdyn data file");
  std::istringstream names(t.header.back());
  for (std::string n; names >> n;) t.columns.push_back(n);
  t.header.pop_back();
  t.body = body.str();
  return t;
}

std::vector<std::vector<double>> read_table_rows(const std::string& path) {
  const TableText t = read_table_text(path);
  std::vector<std::vector<double>> rows;
  std::istringstream in(t.body);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<double> row;
    for (std::string tok; ls >> tok;) row.push_back(parse_double(tok, "data value in '" + path + "'"));
    rows.push_back(std::move(row));
  }
  return rows;
}


// ---- OutputSet ----------------------------------------------------------------------------

/// One file of a set: its temporary, open until finish().
struct OutputSet::File {
  std::string name, path, tmp;
  std::FILE* file = nullptr;
  std::unique_ptr<char[]> buffer;
  std::string backup;      ///< the old file moved aside during the renames (no RENAME_EXCHANGE)
  bool exchanged = false;  ///< the renames swapped it with the old file, now under `tmp`
  bool placed = false;
};

namespace {

/// Puts the finished temporary of `f` in place, keeping the old file so it can come back.
bool place(OutputSet::File& f) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::symlink_status(f.path, ec);
  if (fs::is_directory(st)) {
    errno = EISDIR;
    return false;
  }
  if (!fs::exists(st)) return f.placed = std::rename(f.tmp.c_str(), f.path.c_str()) == 0;
  if (::renameat2(AT_FDCWD, f.tmp.c_str(), AT_FDCWD, f.path.c_str(), RENAME_EXCHANGE) == 0)
    return f.placed = f.exchanged = true;
  // No exchange on this filesystem: the old file moves aside first, so that it can come back.
  const std::string aside = f.tmp + ".old";
  if (std::rename(f.path.c_str(), aside.c_str()) != 0) return false;
  if (std::rename(f.tmp.c_str(), f.path.c_str()) == 0) {
    f.backup = aside;
    return f.placed = true;
  }
  const int saved = errno;
  std::rename(aside.c_str(), f.path.c_str());
  errno = saved;
  return false;
}

/// Puts the previous file back (or takes the new one away if there was none); the new one
/// returns to its temporary.
void undo(OutputSet::File& f) {
  if (f.exchanged) {
    ::renameat2(AT_FDCWD, f.tmp.c_str(), AT_FDCWD, f.path.c_str(), RENAME_EXCHANGE);
  } else {
    std::rename(f.path.c_str(), f.tmp.c_str());
    if (!f.backup.empty()) std::rename(f.backup.c_str(), f.path.c_str());
  }
  f.placed = f.exchanged = false;
  f.backup.clear();
}

/// Blocks the signals of install_signal_cleanup() for its lifetime (pending ones arrive after).
class BlockCleanupSignals {
 public:
  BlockCleanupSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockCleanupSignals() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  BlockCleanupSignals(const BlockCleanupSignals&) = delete;
  BlockCleanupSignals& operator=(const BlockCleanupSignals&) = delete;

 private:
  sigset_t old_;
};

}  // namespace

OutputSet::OutputSet(std::string dir, std::vector<std::string> family) : dir_(std::move(dir)), family_(std::move(family)) {}

OutputSet::~OutputSet() {
  if (!done_) discard();
}

std::string OutputSet::path(const std::string& name) const { return (std::filesystem::path(dir_) / name).string(); }

void OutputSet::write(const std::string& name, std::string_view bytes) {
  TAPDYN_ASSERT(!done_ && std::find(family_.begin(), family_.end(), name) != family_.end());
  auto it = std::find_if(files_.begin(), files_.end(), [&](const auto& f) { return f->name == name; });
  if (it == files_.end()) {
    auto f = std::make_unique<File>();
    f->name = name;
    f->path = path(name);
    // The checks and the temporary of AtomicFile (a device in the way is refused; a temporary
    // left by a killed run is removed).
    check_regular_output(f->path, "output file");
    remove_stale_temporaries(f->path);
    f->tmp = f->path + ".tmp." + std::to_string(::getpid());
    constexpr std::size_t buffer_size = std::size_t{1} << 20;
    f->buffer = std::make_unique_for_overwrite<char[]>(buffer_size);
    files_.reserve(files_.size() + 1);   // the push_back below cannot throw once the file exists
    register_temporary(f->tmp.c_str());  // before the file exists (see AtomicFile)
    f->file = std::fopen(f->tmp.c_str(), "wb");
    if (!f->file) {
      const std::string reason = std::strerror(errno);
      unregister_temporary(f->tmp.c_str());
      discard();
      throw IoError("cannot write output file '" + f->path + "': " + reason);
    }
    std::setvbuf(f->file, f->buffer.get(), _IOFBF, buffer_size);
    files_.push_back(std::move(f));
    it = files_.end() - 1;
  }
  File& f = **it;
  TAPDYN_ASSERT(f.file != nullptr);
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.file) != bytes.size()) {
    const std::string reason = std::strerror(errno);
    discard();
    throw IoError("write to '" + f.path + "' failed: " + reason);
  }
}

void OutputSet::write_table(const std::string& name, const Provenance& p, const std::vector<std::string>& columns,
                            const std::string& body) {
  write(name, table_header(p, columns));
  write(name, body);
}

void OutputSet::finish() {
  for (auto& f : files_) {
    if (!f->file) continue;
    const bool ok = std::fflush(f->file) == 0;
    const int flush_errno = errno;
    const int close_rc = std::fclose(f->file);
    const std::string reason = std::strerror(ok ? errno : flush_errno);
    f->file = nullptr;
    if (!ok || close_rc != 0) {
      discard();
      throw IoError("cannot finish output file '" + f->path + "': " + reason);
    }
  }
}

void OutputSet::discard() {
  done_ = true;
  for (auto& f : files_) {
    if (f->file) std::fclose(f->file);
    f->file = nullptr;
    std::remove(f->tmp.c_str());
    unregister_temporary(f->tmp.c_str());
  }
}

void OutputSet::commit() {
  TAPDYN_ASSERT(!done_);
  // 1. Every temporary complete (a full disk fails here, before anything is renamed).
  finish();
  // 2. The renames, not to be split by an interrupt; a failed one undoes those before it.
  const BlockCleanupSignals blocked;
  for (auto& f : files_) {
    if (place(*f)) continue;
    const std::string reason = std::strerror(errno);
    for (auto& g : files_)
      if (g->placed) undo(*g);
    discard();
    throw IoError("cannot finish output file '" + f->path + "': " + reason + "; none of this run's files in '" + dir_ +
                  "' was replaced");
  }
  done_ = true;
  for (auto& f : files_) {
    if (f->exchanged) std::remove(f->tmp.c_str());  // the old file
    if (!f->backup.empty()) std::remove(f->backup.c_str());
    unregister_temporary(f->tmp.c_str());
  }
  // 3. The family's files that this run did not write are an earlier run's: removed.
  for (const auto& name : family_) {
    if (std::any_of(files_.begin(), files_.end(), [&](const auto& f) { return f->name == name; })) continue;
    const std::string stale = path(name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(stale, ec))) continue;
    if (!std::filesystem::remove(stale, ec) && ec)
      throw IoError("wrote the files of this run into '" + dir_ + "' but cannot remove the earlier run's '" + stale +
                    "': " + ec.message());
  }
}

std::vector<std::string> OutputSet::paths() const {
  std::vector<std::string> v;
  for (const auto& f : files_) v.push_back(f->path);
  return v;
}

std::vector<std::string> OutputSet::temporaries() const {
  std::vector<std::string> v;
  for (const auto& f : files_) v.push_back(f->tmp);
  return v;
}

}  // namespace tapdyn
