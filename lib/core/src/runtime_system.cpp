// SPDX-License-Identifier: MIT
#include "tapdyn/core/runtime_system.hpp"

#include <map>
#include <mutex>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn {

namespace {

struct RuntimeTable {
  std::mutex mutex;
  std::map<const SystemInfo*, std::shared_ptr<const RuntimeSystem>> systems;
  SystemFileLoader loader;
};

RuntimeTable& table() {
  static RuntimeTable t;
  return t;
}

}  // namespace

const SystemInfo& register_runtime_system(SystemInfo info, std::shared_ptr<const RuntimeSystem> sys) {
  TAPDYN_ASSERT(sys != nullptr);
  if (info.kind != SystemKind::map && info.kind != SystemKind::flow)
    throw InvalidArgument("run-time system " + info.name + ": only maps and flows can be defined at run time");
  if (static_cast<int>(info.variables.size()) != sys->dimension() ||
      static_cast<int>(info.parameters.size()) != sys->parameter_count())
    throw InvalidArgument("run-time system " + info.name + ": descriptor and implementation disagree on the dimension");
  if (info.origin == "built-in") info.origin = "run-time";
  const SystemInfo& stored = SystemRegistry::instance().add(std::move(info));
  RuntimeTable& t = table();
  const std::lock_guard lock(t.mutex);
  t.systems[&stored] = std::move(sys);
  return stored;
}

std::shared_ptr<const RuntimeSystem> runtime_system(const SystemInfo& entry) {
  if (entry.origin == "built-in") return nullptr;
  RuntimeTable& t = table();
  const std::lock_guard lock(t.mutex);
  const auto it = t.systems.find(&entry);
  return it == t.systems.end() ? nullptr : it->second;
}

void set_system_file_loader(SystemFileLoader loader) {
  RuntimeTable& t = table();
  const std::lock_guard lock(t.mutex);
  t.loader = std::move(loader);
}

std::string load_system_file(const std::string& path) {
  SystemFileLoader loader;
  {
    RuntimeTable& t = table();
    const std::lock_guard lock(t.mutex);
    loader = t.loader;
  }
  if (!loader) throw InvalidArgument("--system-file " + path + ": this program cannot read equation files");
  return loader(path);
}

}  // namespace tapdyn
