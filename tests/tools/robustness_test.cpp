// SPDX-License-Identifier: MIT
// Progress (--progress, --quiet) on every long run, and the table-driven bad-input suite: every
// value flag of every registered subcommand and every case-file key, enumerated by the hidden
// `tapdyn __flags` (tools/flags.cpp), so a new flag or key joins without editing a list here.
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/catch.hpp"
#include "support/files.hpp"
#include "support/run.hpp"

using tapdyn::testing::run_tapdyn;
using tapdyn::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string src = TAPDYN_SOURCE_DIR;

/// Short runs, one per kind of long run (each well under a second in the ci build).
const std::vector<std::string>& short_runs() {
  static const std::vector<std::string> r{
      "orbit --system henon --record 2000",
      "sweep --system logistic --param r=3:3.9:20 --record 50 --transient 50",
      "sweep --system rossler --param c=4:5:3 --plane x=0 --direction - --crossings 3 --transient 1",
      "scan2d --system henon --param a=1:1.2:3 --param2 b=0.2:0.3:3 --record 20 --transient 20",
      "lyapunov --system henon --iterations 2000",
      "lyapunov --system lorenz --time 10 --transient 1 --interval 0.5",  // 20 intervals: one per block
      "poincare --system lorenz --plane z=27 --direction + --crossings 5",
      "hamiltonian --system vortices --config ngon:3 --dt 1e-2 --steps 100",
      "invariants --system vortices --config ngon:3 --dt 1e-2 --steps 20",
      "dimension --system henon --points 500",
      "periodic --system logistic --set r=4 --period 3 --seeds 50",
      "continue --system henon --param a=0.2:1 --start 0.3 --ic 0.9,0.27 --max-points 30",
  };
  return r;
}

/// The file with its "# command:" line dropped (the one line that names the flags given).
std::string without_command(const std::string& path) {
  std::istringstream in(tapdyn::testing::slurp(path));
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("# command:", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("the flag --progress: progress lines on stderr, the data file byte for byte the same", "[unit]") {
  TempDir d("progress");
  for (const std::string& run : short_runs()) {
    CAPTURE(run);
    const std::string a = d.file("plain.dat"), b = d.file("progress.dat");
    const auto plain = run_tapdyn(run + " -o '" + a + "'");
    const auto shown = run_tapdyn(run + " --progress -o '" + b + "'");
    CAPTURE(plain.err, shown.err);
    REQUIRE(plain.status == 0);
    REQUIRE(shown.status == 0);
    // Log mode (stderr is a file here): a first line "LABEL: 0/N" and a last "LABEL: done N/N in T s".
    CHECK(shown.err.find(": 0/") != std::string::npos);
    // ... or "LABEL: stopped at K/N in T s" for a run that ends before its bound (a branch that
    // leaves the parameter interval after 16 of --max-points 30).
    CHECK((shown.err.find(": done ") != std::string::npos || shown.err.find(": stopped at ") != std::string::npos));
    CHECK(shown.err.find('\r') == std::string::npos);
    CHECK(plain.err.find(": done ") == std::string::npos);  // not a terminal: no progress by default
    CHECK(without_command(a) == without_command(b));
    CHECK(shown.out == plain.out);
  }
  // Also on standard output: the same bytes.
  const auto p = run_tapdyn("orbit --system henon --record 100 --progress");
  const auto q = run_tapdyn("orbit --system henon --record 100");
  CHECK(p.status == 0);
  std::string po = p.out, qo = q.out;
  for (std::string* s : {&po, &qo}) s->erase(s->find("# command:"), s->find('\n', s->find("# command:")) - s->find("# command:"));
  CHECK(po == qo);
}

TEST_CASE("the flag --quiet: nothing on stderr for a successful run; the messages still come on failure", "[unit]") {
  TempDir d("quiet");
  for (const std::string& run : short_runs()) {
    CAPTURE(run);
    const auto r = run_tapdyn(run + " --quiet -o '" + d.file("q.dat") + "'");
    CHECK(r.status == 0);
    CHECK(r.err.empty());
  }
  const auto both = run_tapdyn("orbit --system henon --record 5 --quiet --progress");
  CHECK(both.status == 2);  // they exclude each other
  CHECK(both.err_lines() == 1);
  // A failing run (the orbit escapes: exit 1) under --quiet still says why.
  const auto esc = run_tapdyn("orbit --system henon --set a=3 --record 100 --quiet -o '" + d.file("e.dat") + "'");
  CHECK(esc.status == 1);
  CHECK_FALSE(esc.err.empty());
}

// ---------------------------------------------------------------------------------------------
// The bad-input suite.

namespace {

struct FlagRow {
  std::string sub, flag, type;  // type: integer, real, text, switch
};
struct KeyRow {
  std::string kind, key, type;  // kind: dem, hamiltonian; type: integer, real, bool, string
};

/// `tapdyn __flags`: every registered subcommand's flags and every case key.
void enumerate(std::vector<FlagRow>& flags, std::vector<KeyRow>& keys) {
  const auto r = run_tapdyn("__flags");
  REQUIRE(r.status == 0);
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream w(line);
    std::string what, a, b, c;
    w >> what >> a >> b >> c;
    if (what == "flag") flags.push_back({a, b, c});
    else if (what == "key") keys.push_back({a, b, c});
  }
}

/// The taps.dat of a one-sphere Fig. 5 column over 1 s (10 taps), written once, for fit's base.
const std::string& fit_input() {
  static const std::string path = [] {
    static TempDir d("fit_input");
    const std::string dir = d.file("dem");
    const auto r = run_tapdyn("dem --case " + src + "/data/cases/fig5.toml --set n_spheres=1 --set duration=1 -o '" + dir + "'");
    REQUIRE(r.status == 0);
    return "'" + dir + "/taps.dat'";
  }();
  return path;
}

/// A small run per subcommand (several for those with several modes); the value under test is
/// appended, and a flag the base already gives is taken out of it first. A subcommand with value
/// flags must have a base here (the enumeration test fails otherwise), so a new subcommand
/// joins with one line; its flags join by themselves.
const std::map<std::string, std::vector<std::string>>& bases() {
  static const std::map<std::string, std::vector<std::string>> b{
      {"orbit", {"--system henon --record 5"}},
      {"sweep",
       {"--system logistic --param r=3:3.5:2 --record 3 --transient 3",
        "--system rossler --param c=4:5:2 --plane x=0 --crossings 2 --transient 0"}},
      {"lyapunov", {"--system henon --iterations 100 --transient 10", "--system lorenz --time 10 --transient 0 --interval 0.5"}},
      {"scan2d", {"--system henon --param a=1:1.2:2 --param2 b=0.2:0.3:2 --record 3 --transient 3"}},
      {"periodic", {"--system logistic --set r=4 --period 2 --seeds 3"}},
      {"continue", {"--system henon --param a=0.2:1 --start 0.3 --ic 0.9,0.27 --max-points 10"}},
      {"hamiltonian", {"--system vortices --config ngon:3 --dt 1e-2 --steps 10"}},
      {"invariants", {"--system vortices --config ngon:3 --dt 1e-2 --steps 10"}},
      {"poincare", {"--system lorenz --plane z=27 --crossings 2", "--system duffing --strobe 0 --crossings 2"}},
      {"dimension", {"--system henon --points 200"}},
      {"dem", {"--case " + src + "/data/cases/fig4.toml --set duration=0.01"}},
      {"bsr", {"--case " + src + "/data/cases/fig4.toml --set duration=0.01"}},
      {"compare", {"--case " + src + "/data/cases/fig4.toml --set duration=0.01"}},
      {"bihamiltonian", {"--system toda --n 3 --samples 2"}},
      {"fit", {"--model tapped-ball --input " + fit_input()}},
      {"validate",
       {"--case " + src + "/data/cases/fig5.toml --set n_spheres=1 --param amplitude=0.1:0.2:2 --taps 4 --transient 1 "
        "--flip-rounds 0 --divergence-values 0 --fit-values 0 --trial-taps 4 --model-transient 100"}},
  };
  return b;
}

/// Flags that are not values of the run (output paths, help) or are exercised elsewhere.
bool skipped(const FlagRow& f) {
  static const std::set<std::string> s{"--help", "--output", "--plot", "--threads"};  // --threads: cli_test
  return f.type != "integer" && f.type != "real" ? true : s.count(f.flag) > 0;
}

/// Drops `flag VALUE` from a base command's words.
std::string without_flag(const std::string& base, const std::string& flag) {
  std::istringstream in(base);
  std::string w, out;
  while (in >> w) {
    if (w == flag) {
      in >> w;
      continue;
    }
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

/// Whether the one stderr line of a refusal names what was wrong (the flag or key).
bool names_it(const std::string& err, const std::string& what) {
  std::string bare = what;
  while (!bare.empty() && bare.front() == '-') bare.erase(0, 1);
  std::string snake = bare;
  for (char& ch : snake)
    if (ch == '-') ch = '_';
  return err.find(bare) != std::string::npos || err.find(snake) != std::string::npos;
}

/// The outcome of one bad value: refused (exit 2, one line naming the flag, no file left), or
/// run to completion as a legitimate value (exit 0 or 1, within the time limit). Anything
/// else (a crash, a hang, an exit code outside 0/1/2, a refusal in several lines or naming
/// something else, a file left behind) is a defect and is returned as a message.
std::string judge(const std::string& cmd, const std::string& what, const TempDir& d, int limit) {
  const auto r = run_tapdyn(cmd, limit);
  std::string bad;
  if (r.status == tapdyn::testing::timed_out) bad = "did not finish within " + std::to_string(limit) + " s";
  else if (r.status < 0 || r.status > 2) bad = "exit " + std::to_string(r.status) + " (crash?)";
  else if (r.status == 2) {
    if (r.err_lines() != 1) bad = "refused in " + std::to_string(r.err_lines()) + " stderr lines";
    else if (!names_it(r.err, what)) bad = "the refusal does not name " + what;
    for (const auto& e : fs::directory_iterator(d.path)) bad += " left " + e.path().filename().string();
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d.path)) fs::remove_all(e.path(), ec);
  return bad.empty() ? bad : cmd + ": " + bad + (r.err.empty() ? "" : " [stderr: " + r.err.substr(0, 300) + "]");
}

/// Output arguments of a subcommand into `d`.
std::string output_of(const std::string& sub, const TempDir& d) {
  if (sub == "dem" || sub == "bsr" || sub == "compare") return " -o '" + d.file("out") + "'";
  return " -o '" + d.file("out.dat") + "'";
}

/// Runs every case for the flags selected by `take(index)`; returns the defects.
template <class Take>
std::vector<std::string> flag_suite(const std::vector<std::string>& values, Take take, int limit) {
  std::vector<FlagRow> flags;
  std::vector<KeyRow> keys;
  enumerate(flags, keys);
  TempDir d("badflags");
  std::vector<std::string> defects;
  long long index = 0;
  for (const FlagRow& f : flags) {
    if (skipped(f)) continue;
    const auto it = bases().find(f.sub);
    if (it == bases().end()) {
      defects.push_back(f.sub + " has value flags (" + f.flag + ") but no base command in bad_input bases()");
      continue;
    }
    for (const std::string& base : it->second)
      for (const std::string& v : values) {
        if (f.type == "integer" || f.type == "real")
          if (!take(index++)) continue;
        const std::string cmd = f.sub + " " + without_flag(base, f.flag) + " " + f.flag + " " + v + output_of(f.sub, d);
        if (std::string bad = judge(cmd, f.flag, d, limit); !bad.empty()) defects.push_back(bad);
      }
  }
  return defects;
}

void report(const std::vector<std::string>& defects) {
  for (const auto& x : defects) UNSCOPED_INFO(x);
  CHECK(defects.empty());
}

}  // namespace

TEST_CASE("bad input: every subcommand with value flags has a base run, and __flags lists them", "[unit]") {
  std::vector<FlagRow> flags;
  std::vector<KeyRow> keys;
  enumerate(flags, keys);
  CHECK(flags.size() > 100);  // 15 subcommands, most with several value flags
  std::set<std::string> subs;
  for (const auto& f : flags)
    if (!skipped(f)) subs.insert(f.sub);
  for (const auto& s : subs) {
    CAPTURE(s);
    CHECK(bases().count(s) == 1);
  }
  std::set<std::string> kinds;
  for (const auto& k : keys) kinds.insert(k.kind);
  CHECK(kinds == std::set<std::string>{"dem", "hamiltonian"});
  // __flags is hidden from help and from the nearest-name list.
  CHECK(run_tapdyn("--help").out.find("__flags") == std::string::npos);
}

TEST_CASE("bad input: nan and inf for every value flag are refused in one line", "[unit]") {
  // Parsing refuses them (cli::bind_option), so these runs are short whatever the flag.
  report(flag_suite({"nan", "inf"}, [](long long) { return true; }, 20));
}

TEST_CASE("bad input: -1, 0 and 1e300 for a sample of the value flags", "[unit]") {
  // One case in 5 (deterministic), so the default tier stays short; [.slow] runs them all.
  report(flag_suite({"-1", "0", "1e300"}, [](long long i) { return i % 5 == 0; }, 20));
}

TEST_CASE("bad input: -1, 0 and 1e300 for every value flag", "[.slow]") {
  report(flag_suite({"-1", "0", "1e300"}, [](long long) { return true; }, 60));
}

TEST_CASE("bad input: a value of the wrong type for every case-file key is refused in one line", "[unit]") {
  std::vector<FlagRow> flags;
  std::vector<KeyRow> keys;
  enumerate(flags, keys);
  TempDir d("badkeys");
  TempDir cases("badkeys_cases");
  std::vector<std::string> defects;
  for (const KeyRow& k : keys) {
    const std::string base_case = src + (k.kind == "dem" ? "/data/cases/fig4.toml" : "/data/cases/vortex_collapse.toml");
    // Wrong types: a string for a number or a bool, a fraction for an integer, a number for a string.
    std::vector<std::string> wrong;
    if (k.type == "integer") wrong = {"\"abc\"", "1.5"};
    else if (k.type == "real") wrong = {"\"abc\""};
    else if (k.type == "bool") wrong = {"\"yes\"", "1"};
    else wrong = {"3"};
    for (const std::string& v : wrong) {
      // The case file with the key's line replaced (or added at the top, before any table).
      std::istringstream in(tapdyn::testing::slurp(base_case));
      std::string text = k.key + " = " + v + "\n";
      for (std::string line; std::getline(in, line);)
        if (line.rfind(k.key + " ", 0) != 0 && line.rfind(k.key + "=", 0) != 0) text += line + "\n";
      const std::string file = cases.file(k.kind + "_" + k.key + ".toml");
      {
        std::ofstream(file) << text;
      }
      const std::vector<std::string> subs = k.kind == "dem" ? std::vector<std::string>{"dem", "bsr"}
                                                            : std::vector<std::string>{"hamiltonian"};
      for (const std::string& sub : subs) {
        // Short runs: a flag for the length (flags win over the case), unless that is the key.
        std::string len = k.kind == "dem" ? (k.key == "duration" ? "" : " --set duration=0.01")
                                          : (k.key == "steps" ? "" : " --steps 10");
        const std::string cmd = sub + " --case '" + file + "'" + len + output_of(sub, d);
        const auto r = run_tapdyn(cmd, 20);
        std::string bad;
        if (r.status != 2) bad = "exit " + std::to_string(r.status) + ", not refused";
        else if (r.err_lines() != 1) bad = "refused in " + std::to_string(r.err_lines()) + " lines";
        else if (r.err.find(k.key) == std::string::npos) bad = "the refusal does not name " + k.key;
        for (const auto& e : fs::directory_iterator(d.path)) {
          bad += " left " + e.path().filename().string();
          std::error_code ec;
          fs::remove_all(e.path(), ec);
        }
        if (!bad.empty()) defects.push_back(k.key + " = " + v + ": " + cmd + ": " + bad + " [" + r.err.substr(0, 200) + "]");
      }
    }
  }
  report(defects);
}
