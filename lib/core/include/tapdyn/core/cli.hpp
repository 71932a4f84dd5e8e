// SPDX-License-Identifier: MIT
#pragma once
/// Command-line plumbing shared by every subcommand: flag binding from field visitors,
/// the exit-code convention, and the common flags.
///
/// Exit codes: 0 success, 1 numerical failure (or a FAIL verdict), 2 usage or input error.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "tapdyn/core/number.hpp"
#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_usage = 2;
/// The exit code of a backend's status: 0 for ok, 1 (numerical failure) otherwise.
inline int exit_code(Status s) { return s == Status::ok ? exit_ok : exit_failure; }

/// snake_case field name → "--kebab-case" flag.
std::string flag_name(std::string_view field);

/// Binds one option field to a flag. Integers accept "1e6"-style exact values; doubles
/// must be finite; bools become switches. The help text shows the default.
void bind_option(CLI::App& app, std::string_view field, long long& ref, const std::string& help);
void bind_option(CLI::App& app, std::string_view field, int& ref, const std::string& help);
void bind_option(CLI::App& app, std::string_view field, double& ref, const std::string& help);
void bind_option(CLI::App& app, std::string_view field, bool& ref, const std::string& help);

/// Binds every field of an options struct that has `visit_fields(opts, visitor)`.
template <class Options>
void bind_fields(CLI::App& app, Options& opts) {
  visit_fields(opts, [&app](std::string_view name, auto& ref, const char* help) {
    bind_option(app, name, ref, help);
  });
}

/// A registered subcommand: its CLI11 app and the function that runs it after parsing.
struct Subcommand {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Refuses an empty argument (InvalidArgument naming its position and the word before it): no
/// subcommand, flag or value of tapdyn is empty, and CLI11 2.1 (Debian 12) loops forever on an
/// empty word followed by an option (found by fuzz_flags: `tapdyn orbit '' --record 5`). Called
/// by run_main before CLI11 sees argv, and by the fuzz target the same way.
void check_arguments(int argc, const char* const* argv);

/// Runs the app: parses argv, runs the selected subcommand, and maps every error to one
/// line on stderr and an exit code (parse errors and InvalidArgument/IoError: 2;
/// --help: 0). `argv_text` is the shell-quoted command line kept for provenance.
int run_main(CLI::App& app, std::vector<Subcommand>& subs, int argc, char** argv);

/// Adds --max-memory BYTES (set_memory_limit; core/memory.hpp) to `app` (one of the common
/// flags, add_common_flags).
void add_memory_flag(CLI::App& app);

/// The command line of the current invocation, shell-quoted (set by run_main).
const std::string& command_line();

}  // namespace tapdyn::cli

namespace tapdyn::cli {

/// Flags every map subcommand shares: the system, its parameter overrides and initial
/// conditions, output, picture and threads.
struct SystemFlags {
  std::string system;
  std::vector<std::string> sets;  ///< raw "NAME=VALUE"
  std::vector<std::string> ics;   ///< raw "X,Y,..."
  std::string output = "-";
  std::string plot;
  int threads = 0;

  /// Parsed --set values.
  std::vector<Assignment> assignments() const;
  /// Parsed --ic values.
  std::vector<std::vector<double>> initial_conditions() const;
};

/// Adds --system NAME | --system file:FILE | --system-file FILE (exactly one if `required`,
/// else at most one), --set, --ic to `app`. A file is read and registered in SystemRegistry
/// through the installed loader (tapdyn::load_system_file) while parsing; `f.system` then
/// holds the registered name.
void add_system_flags(CLI::App& app, SystemFlags& f, bool required = true);
/// A CLI11 check for an option naming a file: an empty value ('') is refused, not taken as
/// "not given".
const CLI::Validator& file_name_check();

/// Rewrites the names of option fields in an error message ("OrbitOptions::record = 0") into the
/// flags of `app` they are bound to ("--record = 0"), for every Type::field whose flag
/// (flag_name(field)) `app` has; in a subcommand that reads a case file (--case and --set) any
/// other field is named as the case key it comes from. run_main applies it to every error.
std::string name_flags(const std::string& message, const CLI::App& app);

/// Adds -o/--output and --plot.
void add_output_flags(CLI::App& app, SystemFlags& f, const std::string& what);
/// Adds --threads.
void add_thread_flag(CLI::App& app, SystemFlags& f);

/// Fails (InvalidArgument) if --plot is given with output to stdout (when the picture is
/// drawn from the data file), checks that the outputs are writable regular files, that no two
/// of them and no output and input (`inputs`: e.g. {case file, "--case"}) are the same file,
/// and, with --plot, that gnuplot is there: all before computing. `extra_outputs` are
/// {path, flag} pairs such as {orbits, "--orbits"}.
void check_outputs(const SystemFlags& f, std::initializer_list<NamedPath> extra_outputs = {},
                   bool plot_reads_output = true, std::initializer_list<NamedPath> inputs = {});

/// One line "tapdyn <tool>: <message>" on stderr. Under --quiet it is held back and written
/// only if the run fails (exit status other than 0), so a successful quiet run is silent.
void inform(const std::string& tool, const std::string& message);
/// Free text (a report of several lines, ending in a newline) on stderr, held back like
/// `inform` under --quiet.
void note(const std::string& text);

/// The flags every subcommand has, bound once by `run_main` on each subcommand's app:
/// `--max-memory` (add_memory_flag), `--progress` (show progress with an ETA on stderr even when it is not a terminal: one
/// line every few seconds) and `--quiet` (no progress and no messages on stderr unless the
/// run fails). Without either, progress shows when stderr is a terminal.
void add_common_flags(CLI::App& app);
/// True under --quiet.
bool quiet();

}  // namespace tapdyn::cli
