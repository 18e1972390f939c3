find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module directory keeps link times down on a 2-core machine.
# Every directory under tests/ but support/ is a module; cli needs the forage executable, dds
# that and the DDS target.
file(GLOB FORAGE_TEST_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(FORAGE_TEST_MODULES "")
foreach(dir IN LISTS FORAGE_TEST_DIRS)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir STREQUAL "support")
    if((NOT dir STREQUAL "cli" OR TARGET forage) AND (NOT dir STREQUAL "dds" OR (TARGET forage_dds AND TARGET forage)))
      list(APPEND FORAGE_TEST_MODULES ${dir})
    endif()
  endif()
endforeach()
# A module may also have a CMakeLists.txt, for what its sources alone cannot say: more libraries
# for test_<module>, or tests that are not GoogleTest (browser/).
foreach(module IN LISTS FORAGE_TEST_MODULES)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(sources)
    add_executable(test_${module} ${sources})
    target_link_libraries(test_${module} PRIVATE forage_io GTest::gtest_main forage_warnings)
    target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(test_${module} PRIVATE FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               FORAGE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
    if(TARGET forage)
      target_compile_definitions(test_${module} PRIVATE FORAGE_BINARY="$<TARGET_FILE:forage>")
    endif()
    gtest_discover_tests(test_${module} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
