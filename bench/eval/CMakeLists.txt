# bench_eval: batch-evaluator throughput, Google Benchmark microbenchmarks (see
# bench/README.md). Not a test.
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)
add_executable(bench_eval bench_eval.cpp machine_ceiling.cpp)
target_link_libraries(bench_eval PRIVATE hfc_batch hfc_lower benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_eval PRIVATE FREP_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
