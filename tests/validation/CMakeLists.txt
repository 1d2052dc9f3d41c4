# Validation: GPU against CPU on the benchmark models (frep validate's thresholds), and both against
# the CPU reference mode (reported); the gated comparison also once per instruction set of the
# CPU kernels (the avx2 and generic variants).
add_executable(validation_tests gpu_cpu_validation_test.cpp)
target_link_libraries(validation_tests PRIVATE frep_test_backends frep_compare hfc_lower frep_render
                      GTest::gtest_main)
target_compile_definitions(validation_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(validation_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2"
                     DISCOVERY_TIMEOUT 60)
frep_add_isa_tests(validation_tests validation_tests FILTER "*LayersAgree*" LABELS render
                   ENVIRONMENT LP_NUM_THREADS=2)
