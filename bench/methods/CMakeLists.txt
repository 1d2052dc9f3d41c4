# bench_analytic: the analytic method's scalar and packet ray routines, Google Benchmark
# microbenchmarks (see bench/README.md). Not a test.
find_package(benchmark REQUIRED)
add_executable(bench_analytic bench_analytic.cpp)
target_link_libraries(bench_analytic PRIVATE hfc_methods hfc_lower hfc_eval benchmark::benchmark)
target_compile_definitions(bench_analytic PRIVATE FREP_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
