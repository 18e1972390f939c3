# The vector kernels' header is the planning module's own (src/planning/simd/), not installed.
target_include_directories(test_planning PRIVATE ${PROJECT_SOURCE_DIR}/src/planning)
