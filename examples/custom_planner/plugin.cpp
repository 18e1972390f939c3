// The plugin: `forage bench --plugin libstraight.so --planners straight,swbfo ...`.

#include <forage/planning/plugin.hpp>

#include "straight_planner.hpp"

namespace {

void register_straight(const forage::PluginHost& host) { host.register_planner(custom::straight_registration()); }

}  // namespace

FORAGE_PLUGIN(register_straight)
