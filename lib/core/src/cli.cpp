// SPDX-License-Identifier: MIT
#include "tapdyn/core/cli.hpp"

#include "tapdyn/core/runtime_system.hpp"

#include <cctype>
#include <cstdio>
#include <iostream>
#include <new>
#include <regex>
#include <stdexcept>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/memory.hpp"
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

void add_memory_flag(CLI::App& app) {
  if (app.get_option_no_throw("--max-memory") != nullptr) return;
  app.add_option_function<std::string>(
         "--max-memory", [](const std::string& text) { set_memory_limit(parse_bytes(text, "--max-memory")); },
         "memory the run may use, in bytes with an optional K, M, G or T suffix (powers of 1024), e.g. 8G; "
         "default: MemAvailable of /proc/meminfo (or ulimit -v if lower). A run whose estimate exceeds it is "
         "refused before it starts")
      ->type_name("BYTES");
}

std::string flag_name(std::string_view field) {
  std::string f = "--";
  for (char c : field) f += (c == '_') ? '-' : c;
  return f;
}

namespace {
/// The flag of `field`, setting `ref = parse(text, flag)`; its help shows the current value.
template <class T, class Parse>
void bind_parsed(CLI::App& app, std::string_view field, T& ref, const std::string& help, const char* type, Parse parse) {
  const std::string flag = flag_name(field);
  app.add_option_function<std::string>(
         flag, [&ref, flag, parse](const std::string& s) { ref = parse(s, flag); }, help)
      ->type_name(type)
      ->default_str(default_text(ref));
}
}  // namespace

void bind_option(CLI::App& app, std::string_view field, long long& ref, const std::string& help) {
  bind_parsed(app, field, ref, help, "N", [](const std::string& s, const std::string& flag) { return parse_integer(s, flag); });
}

void bind_option(CLI::App& app, std::string_view field, int& ref, const std::string& help) {
  bind_parsed(app, field, ref, help, "N", [](const std::string& s, const std::string& flag) {
    const long long v = parse_integer(s, flag);
    if (v < -2147483647LL || v > 2147483647LL) throw InvalidArgument(flag + " = " + s + "; must fit in a 32-bit integer");
    return static_cast<int>(v);
  });
}

void bind_option(CLI::App& app, std::string_view field, double& ref, const std::string& help) {
  bind_parsed(app, field, ref, help, "X", [](const std::string& s, const std::string& flag) { return parse_double(s, flag); });
}

void bind_option(CLI::App& app, std::string_view field, bool& ref, const std::string& help) {
  app.add_flag(flag_name(field), ref, help);
}

const CLI::Validator& file_name_check() {
  static const CLI::Validator v(
      [](std::string& value) -> std::string {
        return value.empty() ? std::string("an empty file name; give a file name, or leave the flag out") : std::string();
      },
      "", "non-empty file name");
  return v;
}

std::string name_flags(const std::string& message, const CLI::App& app) {
  // Library messages name option fields as Type::field (the library knows no flags); the flags
  // are bound here, so this is where the field becomes what the user typed.
  static const std::regex field(R"(\b([A-Z][A-Za-z0-9]*)::([a-z][a-z0-9_]*)\b)");
  // Solvers read by a case file (--case and --set KEY=VALUE) take their other fields from its keys.
  const bool case_keys = app.get_option_no_throw("--case") != nullptr && app.get_option_no_throw("--set") != nullptr;
  std::string out;
  auto begin = message.cbegin();
  for (std::sregex_iterator it(message.begin(), message.end(), field), end; it != end; ++it) {
    const std::smatch& m = *it;
    out.append(begin, m[0].first);
    // A subcommand that binds two option types' fields prefixes one (scan2d: --transient of
    // OrbitOptions, --lyapunov-transient of LyapunovOptions): the type's prefix is tried first.
    std::string type = m[1].str();
    if (type.size() > 7 && type.ends_with("Options")) type.resize(type.size() - 7);
    std::string prefix;
    for (char ch : type) prefix += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const std::string prefixed = flag_name(prefix + "_" + m[2].str()), flag = flag_name(m[2].str());
    if (app.get_option_no_throw(prefixed) != nullptr) out += prefixed;
    else if (app.get_option_no_throw(flag) != nullptr) out += flag;
    else if (case_keys && m[2].str() != "max_steps") out += "case key '" + m[2].str() + "'";  // set from the case file or --set
    else out += m[0].str();
    begin = m[0].second;
  }
  out.append(begin, message.cend());
  return out;
}

void check_arguments(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i)
    if (argv[i] == nullptr || argv[i][0] == '\0')
      throw InvalidArgument("argument " + std::to_string(i) + " is empty" +
                            (i > 1 ? std::string(" (after '") + argv[i - 1] + "')" : std::string()) +
                            "; no subcommand, flag or value of tapdyn is empty (quote a value, do not pass '')");
}

int run_main(CLI::App& app, std::vector<Subcommand>& subs, int argc, char** argv) {
  g_command_line = shell_join(argc, argv);
  const std::string prog = "tapdyn";
  for (auto& s : subs) add_common_flags(*s.app);
  try {
    check_arguments(argc, argv);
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
      std::cerr << name << ": error: " << name_flags(e.what(), *s.app) << "\n";
      return exit_usage;
    } catch (const IoError& e) {
      release_held();
      std::cerr << name << ": error: " << name_flags(e.what(), *s.app) << "\n";
      return exit_usage;
    } catch (const Error& e) {
      release_held();
      std::cerr << name << ": error: " << name_flags(e.what(), *s.app) << "\n";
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
  app.add_option("-o,--output", f.output, what + " ('-' for stdout)")
      ->default_str("-")
      ->type_name("FILE")
      ->check(file_name_check());
  app.add_option("--plot", f.plot, "also draw a PNG picture (gnuplot, pngcairo)")
      ->type_name("FILE.png")
      ->check(file_name_check());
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
  add_memory_flag(app);
  auto* progress = app.add_flag("--progress", g_progress_flag,
                                "show progress with an ETA on stderr even when it is not a terminal "
                                "(a log: one line every few seconds); never changes the outputs");
  auto* quiet_flag = app.add_flag("--quiet", g_quiet_flag,
                                  "nothing on stderr unless the run fails (no progress, no 'wrote' lines)");
  progress->excludes(quiet_flag);
}

}  // namespace tapdyn::cli
