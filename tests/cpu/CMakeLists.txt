# CPU renderer tests (frep_cpu), what only the CPU backend has: packet widths, the primary-ray
# loop, Embree errors, threads and reference mode on a hand-built sphere, the sign grid on the
# benchmark models (the suites every backend runs are in tests/renderer).
find_package(embree 3 REQUIRED)
add_executable(cpu_tests
  packet_width_test.cpp
  primary_directions_test.cpp
  sphere_render_test.cpp)
# the renderer's floating-point flags (cpu/CMakeLists.txt), so the loop vectorises as there
set_source_files_properties(primary_directions_test.cpp PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
target_link_libraries(cpu_tests PRIVATE frep_cpu hfc_batch hfc_eval embree GTest::gtest_main)
gtest_discover_tests(cpu_tests PROPERTIES LABELS "unit;render")

add_executable(cpu_model_tests sign_grid_render_test.cpp)
target_link_libraries(cpu_model_tests PRIVATE frep_cpu hfc_lower frep_render GTest::gtest_main)
target_compile_definitions(cpu_model_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(cpu_model_tests PROPERTIES LABELS render)
