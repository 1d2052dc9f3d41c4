# GPU against CPU with secondary rays on the benchmark models; also once per instruction set of
# the CPU kernels (the avx2 and generic variants). The secondary-ray known answers on every
# backend are in tests/renderer.
add_executable(gpu_cpu_secondary_tests gpu_cpu_secondary_test.cpp)
target_link_libraries(gpu_cpu_secondary_tests PRIVATE frep_test_backends frep_compare hfc_lower
                      frep_render GTest::gtest_main)
target_compile_definitions(gpu_cpu_secondary_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(gpu_cpu_secondary_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
frep_add_isa_tests(gpu_cpu_secondary_tests gpu_cpu_secondary_tests FILTER "*" LABELS render
                   ENVIRONMENT LP_NUM_THREADS=2)
