# Validation: GPU against CPU on the benchmark models (frep validate's thresholds), and both against
# the CPU reference mode (reported). Built once both renderers, the compiler and the layer
# comparison exist.
if(NOT (TARGET frep_gpu AND TARGET frep_cpu AND TARGET frep_compare AND TARGET hfc_lower
        AND TARGET frep_scene))
  return()
endif()
add_executable(validation_tests gpu_cpu_validation_test.cpp)
target_link_libraries(validation_tests PRIVATE frep_gpu frep_cpu frep_compare hfc_lower frep_scene
                      GTest::gtest_main)
target_compile_definitions(validation_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(validation_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2"
                     DISCOVERY_TIMEOUT 60)
