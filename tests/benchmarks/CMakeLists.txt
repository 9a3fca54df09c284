# Google Benchmark programs: built with the tests, run by hand (numbers go in
# notes, never into assertions).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): benchmarks skipped")
  return()
endif()
add_executable(soccerbiped_bench_walk bench_walk.cpp)
target_link_libraries(soccerbiped_bench_walk PRIVATE soccerbiped_builtin_backends benchmark::benchmark)
