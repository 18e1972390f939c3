# examples/custom_planner against the installed package: install this build to a temporary
# prefix, configure and build the example there, run its tests (the conformance suite, and a
# bench of its plugin against swbfo). Needs the forage tool, so only with FORAGE_BUILD_APPS.
# The example is built with this build's compiler and linker flags: a consumer of an ASan build
# (make sanitize) must be instrumented too, or it cannot link against the installed library.
if(TARGET forage)
  add_test(NAME install.custom_planner
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-example ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/custom_planner
                   ${CMAKE_CURRENT_BINARY_DIR}/example "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
  set_tests_properties(install.custom_planner PROPERTIES TIMEOUT 900)
endif()
