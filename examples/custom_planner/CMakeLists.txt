# A planner written outside forage, built against the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<forage's install prefix> && cmake --build build
#   ctest --test-dir build        # the conformance suite, then the bench against swbfo
cmake_minimum_required(VERSION 3.20)
project(custom_planner LANGUAGES CXX)

find_package(forage REQUIRED)
find_package(GTest REQUIRED)

# The planner, once for both the program and the plugin: PIC, as a plugin is a shared object.
add_library(straight_planner STATIC straight_planner.cpp)
target_link_libraries(straight_planner PUBLIC forage::core)
set_target_properties(straight_planner PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The plugin: forage run|bench|params --plugin $<TARGET_FILE:straight>. forage's core is linked
# in, so the .so stands alone; its planners go to the loading forage's registry all the same.
add_library(straight MODULE plugin.cpp)
target_link_libraries(straight PRIVATE straight_planner)

# forage's conformance suite, in a program that registers the planner itself.
add_executable(straight_conformance conformance_test.cpp)
target_link_libraries(straight_conformance PRIVATE straight_planner GTest::gtest)

enable_testing()
add_test(NAME conformance COMMAND straight_conformance)
add_test(NAME bench COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench.sh $<TARGET_FILE:forage::forage> $<TARGET_FILE:straight>
                            ${CMAKE_CURRENT_BINARY_DIR}/bench-out)
