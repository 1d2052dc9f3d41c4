# bench/render: the render benchmark. cpu_render_bench calls the CPU renderer directly;
# run_render_bench.sh runs `frep render --frames` on both backends and prints a table.
add_executable(cpu_render_bench cpu_render_bench.cpp)
target_link_libraries(cpu_render_bench PRIVATE frep_cpu hfc_lower frep_render)
target_compile_definitions(cpu_render_bench PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
