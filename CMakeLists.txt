cmake_minimum_required(VERSION 3.20)
project(forage VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FORAGE_TOP_LEVEL ON)
else()
  set(FORAGE_TOP_LEVEL OFF)
endif()

option(FORAGE_BUILD_TESTS "Build forage's tests" ${FORAGE_TOP_LEVEL})
option(FORAGE_BUILD_APPS "Build the forage command-line tool" ${FORAGE_TOP_LEVEL})
option(FORAGE_BUILD_BENCH "Build forage's Google Benchmark microbenchmarks" ${FORAGE_TOP_LEVEL})
option(FORAGE_BUILD_FUZZ "Build forage's libFuzzer targets (clang; scripts/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

add_library(forage_warnings INTERFACE)
target_compile_options(forage_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion
                                                 -Wno-missing-field-initializers)
# g++ 12 reports -Wrestrict inside libstdc++'s std::string (char_traits.h: the memcpy of an
# inlined string concatenation, "accessing 9223372036854775810 or more bytes") at -O2 and above,
# where no copy can overlap: GCC bug 105329, fixed in GCC 13. Off for g++ 12 alone; any other
# compiler keeps the warning.
target_compile_options(forage_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_GREATER_EQUAL:$<CXX_COMPILER_VERSION>,12>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

# --- core: geometry, world, sensing, planning, robot, swarm, sim, metrics. No third-party deps.
# src/ mirrors include/forage/: one folder a module (docs/architecture.md). A module that
# includes one above it or beside it stops the configuration (cmake/check_layers.cmake).
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                RESULT_VARIABLE FORAGE_LAYERS_STATUS ERROR_VARIABLE FORAGE_LAYERS_ERROR)
if(NOT FORAGE_LAYERS_STATUS EQUAL 0)
  message(FATAL_ERROR "${FORAGE_LAYERS_ERROR}")
endif()
# src/ mirrors include/forage/: one folder a module (docs/architecture.md).
set(FORAGE_CORE_MODULES geometry robot world planning swarm sim validation metrics generators)
set(FORAGE_CORE_SOURCES "")
foreach(module IN LISTS FORAGE_CORE_MODULES)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND FORAGE_CORE_SOURCES ${sources})
endforeach()
# The planners' vector kernels (src/planning/simd/gaussian.hpp): each instruction set's
# instantiation in a file of its own, compiled for it; a run-time dispatch picks one. xsimd is
# header-only, so the core still links nothing.
find_package(xsimd 8 REQUIRED)
set(FORAGE_SIMD_DIR ${PROJECT_SOURCE_DIR}/src/planning/simd)
list(APPEND FORAGE_CORE_SOURCES ${FORAGE_SIMD_DIR}/dispatch.cpp ${FORAGE_SIMD_DIR}/kernels_sse2.cpp
     ${FORAGE_SIMD_DIR}/kernels_avx2.cpp)
# No -mfma: the kernels give the same bits on both sets (gaussian.hpp).
set_source_files_properties(${FORAGE_SIMD_DIR}/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
add_library(forage_core ${FORAGE_CORE_SOURCES})
add_library(forage::core ALIAS forage_core)
# Its headers only: the package's target also asks to link xtl, which the kernels do not use.
target_include_directories(forage_core SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_features(forage_core PUBLIC cxx_std_20)
target_include_directories(forage_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forage_core PRIVATE $<BUILD_INTERFACE:forage_warnings>)
set_target_properties(forage_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

# forage/version.hpp: the git description of the tree, refreshed at every build (cmake/version.cmake)
# and once now, so that the header exists before the first build. A plugin compiles it in, and the
# loader compares it with forage's own (planning/plugin.hpp).
set(FORAGE_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated/include)
set(FORAGE_VERSION_ARGS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION}
    -DOUT=${FORAGE_GENERATED_INCLUDE}/forage/version.hpp -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${FORAGE_VERSION_ARGS})
add_custom_target(forage_version COMMAND ${CMAKE_COMMAND} ${FORAGE_VERSION_ARGS}
                  BYPRODUCTS ${FORAGE_GENERATED_INCLUDE}/forage/version.hpp VERBATIM)
add_dependencies(forage_core forage_version)
target_include_directories(forage_core PUBLIC $<BUILD_INTERFACE:${FORAGE_GENERATED_INCLUDE}>)

# --- io: YAML scenarios, CSV/JSON writers, cairo figures (SVG and PNG), the viewer. The only
# target that links third-party libraries.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(TBB REQUIRED)  # the bench's parallel runs and the parallel executor
# src/io/: scenario/ (scenario I/O), run/ (a run's files), figures/ (and their drawing
# primitives), bench/.
file(GLOB_RECURSE FORAGE_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
add_library(forage_io ${FORAGE_IO_SOURCES})
target_include_directories(forage_io PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
add_library(forage::io ALIAS forage_io)
target_link_libraries(forage_io PUBLIC forage_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
                      PkgConfig::CAIRO TBB::tbb ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:forage_warnings>)
set_target_properties(forage_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)

# --- dds: one process a robot, and a recorder, over Eclipse Cyclone DDS (docs/dds.md). Its own
# target: neither the core nor io links Cyclone.
find_package(CycloneDDS QUIET)
option(FORAGE_DDS "Build forage agent and forage swarm over Cyclone DDS" ${CycloneDDS_FOUND})
if(FORAGE_DDS)
  find_package(CycloneDDS REQUIRED)
  enable_language(C)  # idlc writes the types' descriptors in C
  idlc_generate(TARGET forage_msgs FILES ${PROJECT_SOURCE_DIR}/idl/forage_msgs.idl)
  file(GLOB FORAGE_DDS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/dds/*.cpp)
  add_library(forage_dds ${FORAGE_DDS_SOURCES})
  add_library(forage::dds ALIAS forage_dds)
  target_link_libraries(forage_dds PUBLIC forage_core PRIVATE forage_msgs CycloneDDS::ddsc
                        $<BUILD_INTERFACE:forage_warnings>)
  set_target_properties(forage_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(FORAGE_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  file(GLOB FORAGE_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/forage/*.cpp)
  if(FORAGE_DDS)
    file(GLOB FORAGE_APP_DDS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/forage/dds/*.cpp)
    list(APPEND FORAGE_APP_SOURCES ${FORAGE_APP_DDS_SOURCES})
  endif()
  add_executable(forage ${FORAGE_APP_SOURCES})
  target_link_libraries(forage PRIVATE forage_io fmt::fmt CLI11::CLI11 forage_warnings)
  if(FORAGE_DDS)
    target_link_libraries(forage PRIVATE forage_dds)
    target_compile_definitions(forage PRIVATE FORAGE_HAVE_DDS)
    target_include_directories(forage PRIVATE ${PROJECT_SOURCE_DIR}/apps/forage)
  endif()
  set_target_properties(forage PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

if(FORAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(FORAGE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FORAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- the forage Python package (python/, docs/python.md), with Debian's pybind11. Debian's
# /usr/bin/python3 is the interpreter that has numpy, pandas and matplotlib: it is the default
# unless one is given (-DPYTHON_EXECUTABLE=...).
if(NOT PYTHON_EXECUTABLE AND NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the forage package")
endif()
find_package(pybind11 CONFIG QUIET)
option(FORAGE_PYTHON "Build the forage Python package (needs pybind11)" ${pybind11_FOUND})
if(FORAGE_PYTHON)
  if(NOT pybind11_FOUND)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()

# --- install / export, so that find_package(forage) works.
include(CMakePackageConfigHelpers)
install(TARGETS forage_core forage_io EXPORT forageTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forage DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${FORAGE_GENERATED_INCLUDE}/forage/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/forage)
if(FORAGE_BUILD_APPS)
  # Exported as forage::forage, so that a project can run the installed tool (examples/custom_planner).
  install(TARGETS forage EXPORT forageTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT forageTargets NAMESPACE forage:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
configure_package_config_file(cmake/forageConfig.cmake.in ${PROJECT_BINARY_DIR}/forageConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/forageConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/forageConfig.cmake ${PROJECT_BINARY_DIR}/forageConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
