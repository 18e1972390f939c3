# libFuzzer targets (FORAGE_BUILD_FUZZ, clang only): scripts/fuzz configures a build with
# clang++-16 and -fsanitize=fuzzer-no-link,address,undefined for every target, and runs these.
foreach(target scenario_fuzz run_reader_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE forage_io forage_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
