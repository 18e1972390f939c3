# The layering check (cmake/check_layers.cmake) passes on the source tree and fails on a tree
# where geometry includes sim, so that it is seen to catch what it is for.
add_test(NAME layers.source_tree COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers.catches_an_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers.catches_an_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "include/forage/geometry/upward.hpp: module geometry \\(rank 0\\) includes sim \\(rank 4\\)")
