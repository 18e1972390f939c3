# Plugins for plugin_test.cpp: one that registers a planner, one built for "another forage",
# one that registers a name already taken.
foreach(kind IN ITEMS good foreign taken)
  add_library(test_plugin_${kind} MODULE fixture_plugin.cpp)
  target_compile_definitions(test_plugin_${kind} PRIVATE FIXTURE_${kind})
  target_link_libraries(test_plugin_${kind} PRIVATE forage_core)
  add_dependencies(test_plugin test_plugin_${kind})
  string(TOUPPER ${kind} upper)
  target_compile_definitions(test_plugin PRIVATE PLUGIN_${upper}="$<TARGET_FILE:test_plugin_${kind}>")
endforeach()
