// SPDX-License-Identifier: MIT
#pragma once
/// Data files: a `#` provenance block, a `#` line of column names, then rows of
/// whitespace-separated numbers, written atomically (temporary file + rename).
/// The format is described in docs/formats.md.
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
/// computation starts (IoError naming the path and the system's reason). An existing
/// device or pipe (e.g. /dev/null) is written in place.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes, closes and renames onto the final path. Throws IoError on failure.
  void commit();
  /// Removes the temporary (also done by the destructor when not committed).
  void discard();
  const std::string& path() const { return path_; }
  bool is_stdout() const { return path_ == "-"; }

 private:
  std::string path_;
  std::string tmp_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<char[]> buffer_;  ///< stdio buffer of the temporary (glibc ignores a size without one)
  bool done_ = false;
  bool direct_ = false;  ///< existing device or pipe: written in place, never renamed over
};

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
