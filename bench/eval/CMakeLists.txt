# bench_eval: batch-evaluator throughput, Google Benchmark microbenchmarks (see
# bench/README.md). Not a test.
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)
add_executable(bench_eval bench_eval.cpp machine_ceiling.cpp)
target_link_libraries(bench_eval PRIVATE hfc_batch hfc_lower frep_render benchmark::benchmark
                      Threads::Threads)
target_compile_definitions(bench_eval PRIVATE FREP_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# prune_limit: cell pruning against its limit at points (see bench/README.md). Not a test.
add_executable(prune_limit prune_limit.cpp)
target_link_libraries(prune_limit PRIVATE hfc_methods hfc_lower frep_render)
