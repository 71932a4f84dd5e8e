// SPDX-License-Identifier: MIT
#include "system_file.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/core/system.hpp"
#include "tapdyn/usersys/equation_file.hpp"
#include "tapdyn/usersys/model.hpp"

namespace tapdyn::tools {

std::string load_system_file_for_cli(const std::string& path) {
  static std::map<std::string, std::string> done;  // canonical path -> registered name
  if (path.empty()) throw InvalidArgument("--system-file: empty file name");
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (const auto it = done.find(key); it != done.end()) return it->second;
  const auto model = usersys::load_model(path);
  const usersys::SystemSpec& s = model->spec();
  SystemInfo info;
  info.name = s.name;
  info.kind = s.kind == usersys::SystemKind::map ? SystemKind::map : SystemKind::flow;
  info.description = s.description.empty() ? "user " + std::string(usersys::to_string(s.kind)) + " from " + path : s.description;
  info.source = s.reference.empty() ? "equation file " + path : s.reference + "; equation file " + path;
  for (const auto& v : s.variables) {
    info.variables.push_back(v.name);
    info.default_ic.push_back(v.initial);
    info.variable_units.push_back(v.units);
    info.ic_low.push_back(v.box_low);
    info.ic_high.push_back(v.box_high);
  }
  info.parameters = s.parameters;
  info.plot_variable = s.plot_variable;
  info.forced = s.forcing_period != nullptr;
  if (info.forced) {
    const std::vector<double> p0 = usersys::default_parameters(s);
    info.forcing_period = s.forcing_period_text + " (time units; " + format_double(model->forcing_period(p0.data())) +
                          " at the defaults)";
  }
  info.origin = path;
  info.origin_hash = s.content_hash;
  if (const SystemInfo* other = SystemRegistry::instance().lookup(info.name))
    throw InvalidArgument(path + ": system name '" + info.name + "' is taken by " +
                          (other->origin == "built-in" ? "a built-in system" : "the file " + other->origin) +
                          "; rename it (key 'name')");
  register_runtime_system(std::move(info), model);
  const usersys::BuildInfo& b = model->build();
  for (const auto& n : s.notes) std::cerr << "tapdyn: " << path << ": " << n << "\n";
  std::string how = "tapdyn: " + path + ": " + std::string(usersys::to_string(s.kind)) + " '" + s.name + "', ";
  if (b.backend == usersys::Backend::compiled)
    how += b.cache_hit ? "compiled (cached " + b.object_path + ")"
                       : "compiled in " + format_double(std::round(b.compile_seconds * 1000.0) / 1000.0) + " s (" + b.object_path + ")";
  else
    how += "interpreted" + (b.note.empty() ? std::string() : " (" + b.note + ")");
  std::cerr << how << "\n";
  done[key] = s.name;
  return s.name;
}

}  // namespace tapdyn::tools
