# Fails when a module includes a module above it (docs/architecture.md, "Modules"). Run at
# configure time by CMakeLists.txt, and by ctest on a tree that breaks the rule (tests/layers/).
#   cmake -DROOT=<source tree> -P cmake/check_layers.cmake
# A file belongs to the module of its folder: include/forage/<module>/, src/<module>/ (src/io's
# subfolders are io), apps/ is the top. It may include forage/<other>/ only for a module of a
# lower rank; modules of one rank are independent of each other.
set(FORAGE_LAYERS
    geometry 0
    robot 1 sensing 1
    world 2
    planning 3 swarm 3
    sim 4 validation 4
    metrics 5
    generators 6 testing 6
    io 7 dds 7
    apps 8)

if(NOT ROOT)
  message(FATAL_ERROR "check_layers.cmake: set ROOT to the source tree")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

function(forage_layer module out)
  list(FIND FORAGE_LAYERS ${module} at)
  if(at EQUAL -1)
    set(${out} "" PARENT_SCOPE)
  else()
    math(EXPR at "${at} + 1")
    list(GET FORAGE_LAYERS ${at} rank)
    set(${out} ${rank} PARENT_SCOPE)
  endif()
endfunction()

file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/include/forage/*.hpp ${ROOT}/src/*.hpp ${ROOT}/src/*.cpp
     ${ROOT}/apps/*.hpp ${ROOT}/apps/*.cpp)
set(violations "")
foreach(file IN LISTS files)
  if(file MATCHES "^include/forage/([a-z_]+)/")
    set(module ${CMAKE_MATCH_1})
  elseif(file MATCHES "^src/([a-z_]+)/")
    set(module ${CMAKE_MATCH_1})
  elseif(file MATCHES "^apps/")
    set(module apps)
  else()
    continue()  # include/forage/error.hpp, below every module
  endif()
  forage_layer(${module} rank)
  if(rank STREQUAL "")
    list(APPEND violations "${file}: module '${module}' has no rank in cmake/check_layers.cmake")
    continue()
  endif()
  file(STRINGS ${ROOT}/${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]forage/[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX MATCH "forage/([a-z_]+)/" _ "${line}")
    set(other ${CMAKE_MATCH_1})
    if(other STREQUAL module)
      continue()
    endif()
    forage_layer(${other} other_rank)
    if(other_rank STREQUAL "" OR NOT other_rank LESS rank)
      string(STRIP "${line}" line)
      list(APPEND violations "${file}: module ${module} (rank ${rank}) includes ${other} (rank ${other_rank}): ${line}")
    endif()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "A module includes one above it or beside it (docs/architecture.md):\n  ${text}")
endif()
