// SPDX-License-Identifier: MIT
#include "tapdyn/core/cli.hpp"

#include "tapdyn/core/runtime_system.hpp"

#include <cstdio>
#include <iostream>
#include <new>
#include <stdexcept>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::cli {

namespace {
std::string g_command_line;
bool g_progress_flag = false, g_quiet_flag = false;
/// Messages held back under --quiet (written if the run fails).
std::string g_held;

/// Under --quiet, the held messages go out before an error line (the run failed).
void release_held() {
  if (g_held.empty()) return;
  std::cerr << g_held;
  g_held.clear();
}

/// Largest --threads accepted (oversubscription is allowed: results do not depend on it).
constexpr long long max_threads = 1024;

template <class T>
std::string default_text(const T& v) {
  if constexpr (std::is_same_v<T, double>) return format_double(v);
  else return std::to_string(v);
}
}  // namespace

const std::string& command_line() { return g_command_line; }

std::string flag_name(std::string_view field) {
  std::string f = "--";
  for (char c : field) f += (c == '_') ? '-' : c;
  return f;
}

void bind_option(CLI::App& app, std::string_view field, long long& ref, const std::string& help) {
  const std::string flag = flag_name(field);
  app.add_option_function<std::string>(
         flag, [&ref, flag](const std::string& s) { ref = parse_integer(s, flag); }, help)
      ->type_name("N")
      ->default_str(default_text(ref));
}

void bind_option(CLI::App& app, std::string_view field, int& ref, const std::string& help) {
  const std::string flag = flag_name(field);
  app.add_option_function<std::string>(
         flag,
         [&ref, flag](const std::string& s) {
           const long long v = parse_integer(s, flag);
           if (v < -2147483647LL || v > 2147483647LL) {
             throw InvalidArgument(flag + " = " + s + "; must fit in a 32-bit integer");
           }
           ref = static_cast<int>(v);
         },
         help)
      ->type_name("N")
      ->default_str(default_text(ref));
}

void bind_option(CLI::App& app, std::string_view field, double& ref, const std::string& help) {
  const std::string flag = flag_name(field);
  app.add_option_function<std::string>(
         flag, [&ref, flag](const std::string& s) { ref = parse_double(s, flag); }, help)
      ->type_name("X")
      ->default_str(default_text(ref));
}

void bind_option(CLI::App& app, std::string_view field, bool& ref, const std::string& help) {
  app.add_flag(flag_name(field), ref, help);
}

int run_main(CLI::App& app, std::vector<Subcommand>& subs, int argc, char** argv) {
  g_command_line = shell_join(argc, argv);
  const std::string prog = "tapdyn";
  for (auto& s : subs) add_common_flags(*s.app);
  try {
    app.parse(argc, argv);
    set_progress_mode(g_quiet_flag ? ProgressMode::never : g_progress_flag ? ProgressMode::always : ProgressMode::automatic);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    std::cerr << prog << ": error: " << msg << " (see 'tapdyn --help')\n";
    return exit_usage;
  } catch (const Error& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return exit_usage;
  }
  for (auto& s : subs) {
    if (!s.app->parsed()) continue;
    const std::string name = prog + " " + s.app->get_name();
    try {
      install_signal_cleanup();  // an interrupted run removes its temporary files
      const int rc = s.run();
      // A write error on standard output (a full disk, a closed pipe, /dev/full) is an error
      // of the run, even when the output was small enough to sit in the stream's buffer.
      std::cout.flush();
      if (std::cout.fail() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
        release_held();
        std::cerr << name << ": error: cannot write to standard output\n";
        return exit_usage;
      }
      if (rc != exit_ok) release_held();
      return rc;
    } catch (const std::bad_alloc&) {
      release_held();
      // Unwinding has removed the temporaries of the run's AtomicFiles.
      std::cerr << name << ": error: out of memory: the run needs more memory than this machine gives it "
                           "(reduce the counts: --record, --points, --crossings, cells, spheres)\n";
      return exit_failure;
    } catch (const std::length_error&) {
      release_held();
      std::cerr << name << ": error: out of memory: a requested size exceeds what can be allocated "
                           "(reduce the counts: --record, --points, --crossings, cells, spheres)\n";
      return exit_failure;
    } catch (const InvalidArgument& e) {
      release_held();
      std::cerr << name << ": error: " << e.what() << "\n";
      return exit_usage;
    } catch (const IoError& e) {
      release_held();
      std::cerr << name << ": error: " << e.what() << "\n";
      return exit_usage;
    } catch (const Error& e) {
      release_held();
      std::cerr << name << ": error: " << e.what() << "\n";
      return exit_failure;
    }
  }
  std::cerr << prog << ": error: no subcommand given (see 'tapdyn --help')\n";
  return exit_usage;
}

}  // namespace tapdyn::cli

namespace tapdyn::cli {

std::vector<Assignment> SystemFlags::assignments() const {
  std::vector<Assignment> out;
  for (const auto& s : sets) out.push_back(parse_assignment(s, "--set"));
  return out;
}

std::vector<std::vector<double>> SystemFlags::initial_conditions() const {
  std::vector<std::vector<double>> out;
  for (const auto& s : ics) out.push_back(parse_list(s, "--ic"));
  return out;
}

void add_system_flags(CLI::App& app, SystemFlags& f, bool required) {
  // One of --system NAME, --system file:FILE, --system-file FILE. A file is read and
  // registered (through the loader the program installed, lib/usersys) while the flags are
  // parsed, so everything after the parse sees it as a catalogue entry by name.
  auto* group = app.add_option_group("system", "the system: a catalogue name or an equation file");
  std::string& ref = f.system;
  group
      ->add_option_function<std::string>(
          "--system",
          [&ref](const std::string& v) { ref = v.starts_with("file:") ? load_system_file(v.substr(5)) : v; },
          "system name (see 'tapdyn systems'), or file:FILE for an equation file")
      ->type_name("NAME");
  group
      ->add_option_function<std::string>(
          "--system-file", [&ref](const std::string& v) { ref = load_system_file(v); },
          "equation file (TOML or XPPAUT .ode) defining a map or flow (docs/user-systems.md)")
      ->type_name("FILE");
  if (required) group->require_option(1);
  else group->require_option(0, 1);
  app.add_option("--set", f.sets, "NAME=VALUE: set a parameter (repeatable)")->type_name("NAME=VALUE");
  app.add_option("--ic", f.ics, "initial condition X,Y,... (repeatable; default: the system's)")
      ->type_name("X,Y");
}

void add_output_flags(CLI::App& app, SystemFlags& f, const std::string& what) {
  app.add_option("-o,--output", f.output, what + " ('-' for stdout)")->default_str("-")->type_name("FILE");
  app.add_option("--plot", f.plot, "also draw a PNG picture (gnuplot, pngcairo)")->type_name("FILE.png");
}

void add_thread_flag(CLI::App& app, SystemFlags& f) {
  int& ref = f.threads;
  app.add_option_function<std::string>(
         "--threads",
         [&ref](const std::string& text) {
           // Integers in the 1e6 form too, as for every count flag.
           const long long v = parse_integer(text, "--threads");
           if (v < 0 || v > max_threads)
             throw InvalidArgument("--threads = " + text + "; must be in [0, " + std::to_string(max_threads) + "]");
           ref = static_cast<int>(v);
         },
         "OpenMP threads (0: OpenMP's default, OMP_NUM_THREADS or all cores); results do not depend on it")
      ->default_str("0")
      ->type_name("N");
}

void check_outputs(const SystemFlags& f, std::initializer_list<NamedPath> extra_outputs, bool plot_reads_output,
                   std::initializer_list<NamedPath> inputs) {
  if (plot_reads_output && !f.plot.empty() && f.output == "-") {
    throw InvalidArgument("--plot needs -o FILE: the picture is drawn from the data file");
  }
  check_writable(f.output, "output file");
  for (const auto& e : extra_outputs)
    if (!e.path.empty()) check_writable(e.path, e.what);
  std::vector<NamedPath> outs{{f.output, "output file (-o)"}};
  for (const auto& e : extra_outputs) outs.push_back(e);
  if (!f.plot.empty()) outs.push_back({f.plot, "plot file (--plot)"});
  check_distinct_paths(outs, std::vector<NamedPath>(inputs));
  if (!f.plot.empty()) {
    check_writable(f.plot, "plot file");
    require_gnuplot();
  }
}

void note(const std::string& text) {
  if (g_quiet_flag) g_held += text;
  else std::cerr << text;
}

void inform(const std::string& tool, const std::string& message) {
  note("tapdyn " + tool + ": " + message + "\n");
}

bool quiet() { return g_quiet_flag; }

void add_common_flags(CLI::App& app) {
  auto* progress = app.add_flag("--progress", g_progress_flag,
                                "show progress with an ETA on stderr even when it is not a terminal "
                                "(a log: one line every few seconds); never changes the outputs");
  auto* quiet_flag = app.add_flag("--quiet", g_quiet_flag,
                                  "nothing on stderr unless the run fails (no progress, no 'wrote' lines)");
  progress->excludes(quiet_flag);
}

}  // namespace tapdyn::cli
