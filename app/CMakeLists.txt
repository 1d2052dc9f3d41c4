# app: the `frep` command (build/bin/frep) and frep_compare, the layer comparison that
# tests call directly.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the benchmarks' JSON files

add_library(frep_compare compare.cpp)
frep_headers(frep_compare app/compare.h)
target_link_libraries(frep_compare PUBLIC frep_render)

add_executable(frep
  main.cpp
  options.cpp
  render_job.cpp
  backend.cpp
  gpu_budget.cpp
  memory_budget.cpp
  render_command.cpp
  compare_options.cpp
  compare_command.cpp
  validate_command.cpp
  view_command.cpp
  animate_command.cpp
  animate_frames.cpp
  animate_progress.cpp
  animate_video.cpp
  bench_command.cpp
  bench_common.cpp
  bench_table1.cpp
  bench_accuracy.cpp
  bench_sweep.cpp
  bench_stability.cpp
  bench_child.cpp
  bench_contact_sheet.cpp
  bench_errors.cpp
  bench_stats.cpp
  bench_device.cpp
  bench_output.cpp)
frep_headers(frep app)
target_link_libraries(frep PRIVATE frep_compare frep_render frep_image hfc_lower hfc_methods
  frep_gpu frep_cpu frep_viewer CLI11::CLI11 nlohmann_json::nlohmann_json)

# `frep --version` and the `frep bench` stamp: the project version, and the commit the binary
# was built from (git_commit.h, re-stamped on every build).
add_dependencies(frep frep_git_commit)
target_include_directories(frep PRIVATE ${FREP_GIT_COMMIT_DIR})
set_source_files_properties(main.cpp PROPERTIES COMPILE_DEFINITIONS
  "FREP_VERSION=\"${PROJECT_VERSION}\"")
# `frep bench`: the source tree's assets/ and chart script.
set_source_files_properties(bench_common.cpp PROPERTIES COMPILE_DEFINITIONS
  "FREP_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
