find_package(benchmark REQUIRED)
add_executable(forage_bench planning_bench.cpp sensing_bench.cpp swarm_bench.cpp)
target_link_libraries(forage_bench PRIVATE forage_io benchmark::benchmark_main forage_warnings)
