// SPDX-License-Identifier: MIT
// tapdyn __flags: the machine-readable list of every registered subcommand's value flags and of
// every case-file key, with their types (hidden from --help). The bad-input suite
// (tests/tools/bad_input_test.cpp) reads it, so a new flag or key is tested without editing a list.
#include <iostream>
#include <string>
#include <type_traits>

#include "subcommands.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::tools {

namespace {

/// "integer", "real", "bool" or "string": the type a case key's value must have.
template <class T>
const char* value_type() {
  if constexpr (std::is_same_v<T, bool>) return "bool";
  else if constexpr (std::is_integral_v<T>) return "integer";
  else if constexpr (std::is_floating_point_v<T>) return "real";
  else return "string";
}

/// "integer", "real", "text" or "switch" for a flag, from the value name it shows in --help
/// (cli::bind_option: N for integers, X for reals; PHASE for the stroboscopic phase).
std::string flag_type(const CLI::Option& o) {
  if (o.get_expected_max() == 0) return "switch";
  const std::string t = o.get_type_name();
  if (t == "N" || t == "INT" || t == "UINT") return "integer";
  if (t == "X" || t == "PHASE" || t == "FLOAT") return "real";
  return "text";
}

template <class Config>
void list_keys(const char* kind, Config c) {
  visit_fields(c, [kind](std::string_view name, auto& ref, const char*) {
    std::cout << "key\t" << kind << '\t' << name << '\t' << value_type<std::decay_t<decltype(ref)>>() << '\n';
  });
}

}  // namespace

cli::Subcommand add_flags(CLI::App& app) {
  auto* sub = app.add_subcommand("__flags", "");
  sub->group("");  // hidden from --help (an empty group)
  return {sub, []() {
            // Every other subcommand's app, built on a scratch parent exactly as for a run.
            CLI::App scratch;
            for (const SubcommandEntry& e : registered_subcommands()) {
              if (e.name.starts_with("__")) continue;
              const cli::Subcommand s = e.add(scratch);
              cli::add_common_flags(*s.app);
              for (const CLI::Option* o : s.app->get_options()) {
                if (o->get_lnames().empty()) continue;  // positional arguments, -h
                std::cout << "flag\t" << e.name << "\t--" << o->get_lnames().front() << '\t' << flag_type(*o) << '\n';
              }
            }
            // Case-file keys, from the readers' field visitors: the DEM column (dem, bsr,
            // compare) and the Hamiltonian runs (hamiltonian, invariants).
            list_keys("dem", dem::DemCase{});
            list_keys("hamiltonian", hamiltonian::RunConfig{});
            return cli::exit_ok;
          }};
}

const Registration register_flags{"__flags", 1000, add_flags};

}  // namespace tapdyn::tools
