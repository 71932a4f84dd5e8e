// SPDX-License-Identifier: MIT
#pragma once
/// The files of one run in one directory, committed as a set (docs/cli.md, "Directory outputs are
/// committed as a set"; issue 14).
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/core/table.hpp"

namespace tapdyn {

/// Every file is written to its temporary `FILE.tmp.<pid>` (as AtomicFile does), and only when
/// all of them are complete (flushed and closed, which is where a full disk shows) are they
/// renamed into place, with the signals of install_signal_cleanup() blocked so that an interrupt
/// cannot split the renames. If a rename fails, the ones already made are undone: the directory
/// holds the whole previous set or the whole new one. After the renames, every file of the run
/// kind's `family` that this run did not write is removed, so no stale file of an earlier run
/// (e.g. a trajectories.dat that `--set write_trajectories=false` no longer writes) stands beside
/// the new ones. The temporaries are removed by the destructor (a run that fails or throws before
/// commit) and, once install_signal_cleanup() ran, on SIGINT, SIGTERM and SIGHUP.
class OutputSet {
 public:
  /// `dir` must exist. `family`: the names (no directories) a run of this kind can write, data
  /// files and pictures; only these can be written.
  OutputSet(std::string dir, std::vector<std::string> family);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Appends `bytes` to file `name` (one of the family), opening its temporary on first use:
  /// IoError if it cannot be created (an unwritable directory, a device in its place).
  void write(const std::string& name, std::string_view bytes);
  /// write(name, table_header(p, columns) + body); `body` is whole lines.
  void write_table(const std::string& name, const Provenance& p, const std::vector<std::string>& columns,
                   const std::string& body);
  /// Flushes and closes every temporary (the first step of commit()); IoError on failure, with
  /// every temporary removed. The temporaries stay until commit() or the destructor.
  void finish();
  /// finish(), then renames every file into place and removes the family's stale files. Throws
  /// IoError (nothing renamed, or every rename undone) on failure.
  void commit();
  /// dir/name.
  std::string path(const std::string& name) const;
  /// The final paths of the files written, in the order first written.
  std::vector<std::string> paths() const;
  /// The temporaries of the files written (for tests).
  std::vector<std::string> temporaries() const;

  struct File;  ///< one temporary (table.cpp)

 private:
  void discard();
  std::string dir_;
  std::vector<std::string> family_;
  std::vector<std::unique_ptr<File>> files_;
  bool done_ = false;
};

}  // namespace tapdyn
