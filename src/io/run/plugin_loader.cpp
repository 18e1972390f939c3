#include "forage/io/plugin_loader.hpp"

#include <dlfcn.h>

#include <mutex>
#include <set>
#include <string>

#include "forage/error.hpp"
#include "forage/planning/plugin.hpp"

namespace forage::io {

namespace {

using BuildFn = const char* (*)();
using RegisterFn = void (*)(const PluginHost*);

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError("--plugin", "--plugin '" + path.string() + "': " + what);
}

}  // namespace

void load_plugin(const std::filesystem::path& path) {
  static std::mutex mutex;
  static std::set<void*> loaded;  // handles whose entry point ran; never closed (planners live on)
  std::lock_guard lock(mutex);
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    fail(path, std::string("cannot load it: ") + (why != nullptr ? why : "unknown dlopen error"));
  }
  if (loaded.count(handle) != 0) {
    ::dlclose(handle);  // drops only the reference just taken
    return;
  }
  // A function pointer from dlsym's void*: POSIX guarantees the conversion.
  const auto build = reinterpret_cast<BuildFn>(::dlsym(handle, "forage_plugin_build"));
  const auto entry = reinterpret_cast<RegisterFn>(::dlsym(handle, "forage_register_plugin"));
  if (build == nullptr || entry == nullptr) {
    ::dlclose(handle);
    fail(path, "not a forage plugin: it does not define forage_plugin_build and forage_register_plugin "
               "(FORAGE_PLUGIN, see docs/plugins.md)");
  }
  const std::string theirs = build();
  const std::string ours = FORAGE_PLUGIN_BUILD;
  if (theirs != ours) {
    ::dlclose(handle);
    fail(path, "built for another forage or compiler: it has '" + theirs + "', this forage is '" + ours +
                   "'; rebuild it against this forage");
  }
  const PluginHost host{.abi_version = kPluginAbiVersion, .register_planner = &register_planner};
  try {
    entry(&host);
  } catch (const InputError& e) {
    // Planners registered before the failure stay: the registry never removes one, and the
    // process is about to report the error and end.
    loaded.insert(handle);
    fail(path, e.what());
  }
  loaded.insert(handle);
}

}  // namespace forage::io
