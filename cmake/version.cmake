# Writes OUT (forage/version.hpp) with forage's version: `git describe` of SOURCE_DIR when it is
# a git checkout, else the project's version. Run at every build (a custom target), so a binary
# names the commit it was built from; configure_file leaves the header untouched, and so nothing
# is recompiled, while the description stays the same.
set(FORAGE_VERSION "${PROJECT_VERSION}")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" describe --tags --always --dirty
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE status ERROR_QUIET)
  if(status EQUAL 0 AND NOT described STREQUAL "")
    set(FORAGE_VERSION "${PROJECT_VERSION}+${described}")
  endif()
endif()
configure_file("${SOURCE_DIR}/cmake/version.hpp.in" "${OUT}" @ONLY)
