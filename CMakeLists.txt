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

# --- core: geometry, world, sensing, planning, robot, swarm, sim, metrics. No third-party deps.
file(GLOB FORAGE_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp)
add_library(forage_core ${FORAGE_CORE_SOURCES})
add_library(forage::core ALIAS forage_core)
target_compile_features(forage_core PUBLIC cxx_std_20)
target_include_directories(forage_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(forage_core PRIVATE $<BUILD_INTERFACE:forage_warnings>)
set_target_properties(forage_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

# --- io: YAML scenarios, CSV/JSON writers, cairo figures (SVG and PNG), the viewer. The only
# target that links third-party libraries.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(TBB REQUIRED)  # the bench's parallel runs and the parallel executor
file(GLOB FORAGE_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
add_library(forage_io ${FORAGE_IO_SOURCES})
add_library(forage::io ALIAS forage_io)
target_link_libraries(forage_io PUBLIC forage_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
                      PkgConfig::CAIRO TBB::tbb $<BUILD_INTERFACE:forage_warnings>)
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

# --- install / export, so that find_package(forage) works.
include(CMakePackageConfigHelpers)
install(TARGETS forage_core forage_io EXPORT forageTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/forage DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(FORAGE_BUILD_APPS)
  install(TARGETS forage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT forageTargets NAMESPACE forage:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
configure_package_config_file(cmake/forageConfig.cmake.in ${PROJECT_BINARY_DIR}/forageConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/forageConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/forageConfig.cmake ${PROJECT_BINARY_DIR}/forageConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/forage)
