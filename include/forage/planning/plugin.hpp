#pragma once
// A shared library that adds planners to a forage program: `forage run --plugin libmine.so`
// (and bench, params, validate) loads it with dlopen and calls its one entry point, which
// registers its planners through the host it is given. A plugin declares itself with
//
//   void register_mine(const forage::PluginHost& host) {
//     host.register_planner(forage::planner_registration<MineParams, MinePlanner>(
//         "mine", "one line", std::span(kMineParamTable)));
//   }
//   FORAGE_PLUGIN(register_mine)
//
// The interface between forage and a plugin is C++ (std::function, std::string, a vtable),
// so the two must agree on the C++ ABI: the same compiler, standard library and forage build.
// The loader checks that with a build string the plugin compiled in (FORAGE_PLUGIN_BUILD) and
// refuses a plugin whose string differs from its own: rebuild the plugin against the forage
// you run (docs/plugins.md). A loaded plugin stays loaded until the process ends.

#include "forage/planning/registry.hpp"
#include "forage/version.hpp"

#define FORAGE_PLUGIN_ABI 1

namespace forage {

/// Raised when the host's side of the entry point changes.
inline constexpr int kPluginAbiVersion = FORAGE_PLUGIN_ABI;

/// What forage hands a plugin's entry point. The plugin registers into the host's registry
/// through it, never its own copy (a plugin may link forage's core statically).
struct PluginHost {
  int abi_version = kPluginAbiVersion;
  void (*register_planner)(PlannerRegistration) = nullptr;
};

}  // namespace forage

#define FORAGE_DETAIL_STR2(x) #x
#define FORAGE_DETAIL_STR(x) FORAGE_DETAIL_STR2(x)
#if defined(__clang__)
#define FORAGE_DETAIL_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define FORAGE_DETAIL_COMPILER "g++ " __VERSION__
#else
#define FORAGE_DETAIL_COMPILER "unknown compiler"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define FORAGE_DETAIL_STDLIB "libstdc++ cxx11 abi " FORAGE_DETAIL_STR(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define FORAGE_DETAIL_STDLIB "libc++ " FORAGE_DETAIL_STR(_LIBCPP_VERSION)
#else
#define FORAGE_DETAIL_STDLIB "unknown standard library"
#endif

/// What a plugin and the forage loading it must share, as this translation unit sees it.
#define FORAGE_PLUGIN_BUILD                                                                   \
  "forage plugin abi " FORAGE_DETAIL_STR(FORAGE_PLUGIN_ABI) ", forage " FORAGE_VERSION ", " FORAGE_DETAIL_COMPILER \
                                            ", " FORAGE_DETAIL_STDLIB

/// Defines a plugin's two C entry points: forage_plugin_build(), which the loader compares with
/// its own FORAGE_PLUGIN_BUILD, and forage_register_plugin(), which calls fn(const PluginHost&).
#define FORAGE_PLUGIN(fn)                                                                     \
  extern "C" __attribute__((visibility("default"))) const char* forage_plugin_build() {       \
    return FORAGE_PLUGIN_BUILD;                                                               \
  }                                                                                           \
  extern "C" __attribute__((visibility("default"))) void forage_register_plugin(              \
      const ::forage::PluginHost* host) {                                                     \
    fn(*host);                                                                                \
  }
