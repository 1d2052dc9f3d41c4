# tests/bench: `frep bench table1 | accuracy | stability` end to end at tiny sizes (the files
# and their columns, JSON against CSV, the child-process runner's crash and timeout rows) and
# the chart script on a CSV.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench_command_tests bench_command_test.cpp)
target_link_libraries(bench_command_tests PRIVATE frep_image nlohmann_json::nlohmann_json
  GTest::gtest_main)
add_dependencies(bench_command_tests frep)
target_compile_definitions(bench_command_tests PRIVATE
  FREP_BIN="$<TARGET_FILE:frep>" FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FREP_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/bench/plot/plot_bench.py")
gtest_discover_tests(bench_command_tests PROPERTIES LABELS render)
