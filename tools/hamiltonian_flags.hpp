// SPDX-License-Identifier: MIT
#pragma once
// The flags `tapdyn hamiltonian` and `tapdyn invariants` share, bound to a RunConfig through
// its field visitor (the same keys as the case file).
#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>

#include "tapdyn/core/cli.hpp"
#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::tools {

struct HamiltonianFlags {
  hamiltonian::RunConfig run;
  cli::SystemFlags out;  // -o, --plot (system/--set/--ic are not used here)
};

inline std::string flag_name(std::string_view key) {
  std::string f = "--";
  for (char ch : key) f += ch == '_' ? '-' : ch;
  return f;
}

inline void add_hamiltonian_flags(CLI::App& sub, HamiltonianFlags& f) {
  auto& c = f.run;
  hamiltonian::visit_fields(c, [&sub](std::string_view key, auto& ref, const char* help) {
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(ref)>, std::string>) {
      auto* o = sub.add_option(flag_name(key), ref, help);
      if (key == "config") o->type_name("SPEC");
    } else {
      cli::bind_option(sub, key, ref, help);
    }
  });
  sub.add_option("--case", c.case_file, "TOML case file (data/cases/); explicit flags override it")->type_name("FILE.toml");
  cli::bind_option(sub, "record_every", c.integrate.record_every, "record every this many steps");
  cli::bind_option(sub, "seed", c.seed, "seed of random:N");
}

/// The registered schemes for --help: name, order, structure, systems (from the registry).
inline std::string scheme_help() {
  std::string s = "Schemes (order; S: symplectic, R: symmetric/reversible, A: adaptive; systems):\n";
  for (const auto& k : hamiltonian::schemes()) {
    std::string systems;
    for (std::size_t i = 0; i < k.accepts.size(); ++i)
      if (k.accepts[i]) systems += (systems.empty() ? "" : ",") + std::string(hamiltonian::system_name(i));
    std::string line = "  " + k.name;
    line.resize(std::max<std::size_t>(line.size() + 1, 20), ' ');
    line += std::to_string(k.order) + " " + (k.symplectic ? "S" : "-") + (k.symmetric ? "R" : "-") +
            (k.adaptive ? "A" : "-") + "  " + systems + ": " + k.summary + "\n";
    s += line;
  }
  return s;
}

/// Records which settings were given as flags, so the case file fills only the others.
inline void note_given(const CLI::App& sub, HamiltonianFlags& f) {
  auto& given = f.run.given;
  hamiltonian::visit_fields(f.run, [&](std::string_view key, auto&, const char*) {
    if (sub.count(flag_name(key)) > 0) given.emplace(key);
  });
  for (const char* key : {"record_every", "seed"})
    if (sub.count(flag_name(key)) > 0) given.emplace(key);
}

}  // namespace tapdyn::tools
