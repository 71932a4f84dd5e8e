// SPDX-License-Identifier: MIT
#pragma once
/// Data files: a `#` provenance block, a `#` line of column names, then rows of
/// whitespace-separated numbers, written atomically (temporary file + rename).
/// The format is described in docs/formats.md.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tapdyn {

/// What a data file says about how it was made. Rendered as `# ` lines.
struct Provenance {
  std::string tool;                                          ///< subcommand, e.g. "sweep"
  std::string command_line;                                  ///< the full command, shell-quoted
  std::vector<std::pair<std::string, std::string>> entries;  ///< `key = value` lines, in order
  std::vector<std::string> notes;                            ///< free `#` lines (references, legends)

  void add(std::string key, std::string value);
  void add(std::string key, double value);
  void add(std::string key, long long value);
  void note(std::string line);
  /// The whole block, each line starting with "# ", ending in '\n'.
  std::string render() const;
};

/// Joins argv into one shell-quoted command line (quotes only where needed).
std::string shell_join(int argc, const char* const* argv);
std::string shell_join(const std::vector<std::string>& args);

/// An output file that appears under its final name only on commit(): everything is
/// written to `<path>.tmp.<pid>` in the same directory and renamed, so an interrupted
/// run never leaves a partial file. Path "-" writes to stdout (no temporary).
/// The temporary is opened in the constructor, so an unwritable path fails before any
/// computation starts (IoError naming the path and the system's reason). Only regular files
/// are outputs: an existing device, pipe or socket is refused. Temporaries are removed by
/// discard(), the destructor, and on SIGINT/SIGTERM/SIGHUP once install_signal_cleanup() ran;
/// one left by a killed process (SIGKILL) is removed by the next AtomicFile for the same path.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  /// A file that discards what is written (MPI worker ranks compute, rank 0 writes).
  struct Discard {};
  explicit AtomicFile(Discard);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Writes `bytes`. Data rows (lines not starting with '#') must hold finite numbers: a token
  /// nan, inf or infinity (any case and sign) throws NumericalFailure naming the row and column,
  /// before that chunk is written, and discards the temporary (docs/formats.md).
  void write(std::string_view bytes);
  /// Flushes, closes and renames onto the final path. Throws IoError on failure.
  void commit();
  /// Removes the temporary (also done by the destructor when not committed).
  void discard();
  const std::string& path() const { return path_; }
  bool is_stdout() const { return path_ == "-"; }

  /// Starts counting the non-blank lines and the FNV-1a hash of everything written from now
  /// on (the body of a shard file), for finish_digest().
  void start_digest();
  /// Stops the digest and writes its line, shard_check_line(rows, hash), as the last line.
  void finish_digest();

 private:
  std::string path_;
  std::string tmp_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<char[]> buffer_;  ///< stdio buffer of the temporary (glibc ignores a size without one)
  bool done_ = false;
  bool discard_ = false;         ///< AtomicFile(Discard): writes go to /dev/null, commit does nothing
  bool digest_ = false;          ///< counting rows and hashing (start_digest)
  bool line_has_text_ = false;   ///< the current line has a character other than '\n'
  long long digest_rows_ = 0;
  // The finite-number check of write(): where the previous chunk stopped.
  bool line_start_ = true;       ///< the next byte starts a line
  bool comment_line_ = false;    ///< the current line starts with '#'
  long long data_line_ = 0;      ///< lines written so far (1-based number of the current one)
  int column_ = 0;               ///< tokens started on the current line
  std::string token_;            ///< the current token's first characters (lower case), if short
  bool token_long_ = false;      ///< the current token is longer than any non-finite spelling
  void check_finite(std::string_view bytes);
  std::uint64_t digest_hash_ = 0;
};

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the temporaries of every live
/// AtomicFile and then let the signal end the process (exit status 128 + signal). Called once
/// by the command line's main.
void install_signal_cleanup();

/// Throws IoError unless `path` is "-", does not exist, is a directory (reported by the
/// caller) or is a regular file: outputs are never devices, pipes or sockets.
void check_regular_output(const std::string& path, std::string_view what);

/// A path with what it is to the user (the flag or key that named it), for messages.
struct NamedPath {
  std::string path;
  std::string what;  ///< e.g. "output file (-o)", "--input", "case file"
};
/// Throws IoError if two outputs, or an output and an input, are the same file: the same
/// absolute path, or the same device and inode (hard links, symlinks, "./x" and "x").
/// Empty paths and "-" are skipped.
void check_distinct_paths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs = {});

/// FNV-1a, 64 bits (Fowler, Noll, Vo): `h` is the running hash (start with fnv1a_offset).
inline constexpr std::uint64_t fnv1a_offset = 0xcbf29ce484222325ULL;
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = fnv1a_offset);
/// "# shard check: rows = N, fnv1a64 = HEX\n": the last line of a shard file, so that merge can
/// tell a complete shard from a truncated or edited one.
std::string shard_check_line(long long rows, std::uint64_t hash);
/// Parses a shard_check_line (without or with its '\n'); false if `line` is not one.
bool parse_shard_check_line(std::string_view line, long long& rows, std::uint64_t& hash);

/// Checks that `path` could be created (its directory exists and is writable) without
/// creating it; throws IoError otherwise. "-" is always fine.
void check_writable(const std::string& path, std::string_view what);

/// Checks that directory `dir` exists and is writable, or could be created: its nearest
/// existing ancestor is a writable directory. Creates nothing; throws IoError otherwise.
void check_output_directory(const std::string& dir);

/// Header of a data file: provenance block, then "# " + column names.
std::string table_header(const Provenance& p, const std::vector<std::string>& columns);
/// Writes table_header(p, columns) and `body` (whole lines) to `path` through an AtomicFile.
void write_table(const std::string& path, const Provenance& p, const std::vector<std::string>& columns,
                 const std::string& body);

/// A parsed data file: header lines (without "# "), column names, and the data lines.
struct TableText {
  std::vector<std::string> header;   ///< provenance lines, "# " removed
  std::vector<std::string> columns;  ///< names from the last header line
  std::string body;                  ///< every line after the header, verbatim
};
/// Reads a tapdyn data file; throws IoError if unreadable, InvalidArgument if malformed.
TableText read_table_text(const std::string& path);

/// Reads the numeric rows of a data file (blank lines skipped). For tests and merges.
std::vector<std::vector<double>> read_table_rows(const std::string& path);

}  // namespace tapdyn
