// The fixture plugins of plugin_test.cpp (CMakeLists.txt builds this file three ways).

#include "forage/planning/apf.hpp"
#include "forage/planning/plugin.hpp"

namespace {

void register_fixture(const forage::PluginHost& host) {
#if defined(FIXTURE_taken)
  const char* name = "apf";
#else
  const char* name = "apf_plugin";
#endif
  host.register_planner(forage::planner_registration<forage::ApfParams, forage::ApfPlanner>(
      name, "apf, from a plugin", std::span(forage::kApfParamTable)));
}

}  // namespace

#if defined(FIXTURE_foreign)
// What a plugin built by another compiler or against another forage reports.
extern "C" __attribute__((visibility("default"))) const char* forage_plugin_build() {
  return "forage plugin abi 1, forage 0.0.1, g++ 1.0";
}
extern "C" __attribute__((visibility("default"))) void forage_register_plugin(const forage::PluginHost* host) {
  register_fixture(*host);
}
#else
FORAGE_PLUGIN(register_fixture)
#endif
