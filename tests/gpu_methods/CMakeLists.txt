# The GPU root-search methods against known answers: analytic depth vs the closed form
# (CPU, double) on sphere, ellipsoid, torus and cup, grazing views included; the thin shell that
# a coarse sign search misses and the interval method finds; GPU vs CPU per method.
if(TARGET frep_gpu AND TARGET hfc_lower AND TARGET frep_scene)
  add_executable(gpu_methods_tests analytic_depth_test.cpp thin_shell_test.cpp)
  target_link_libraries(gpu_methods_tests PRIVATE frep_gpu hfc_lower hfc_methods frep_scene GTest::gtest_main)
  target_compile_definitions(gpu_methods_tests PRIVATE
    FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gtest_discover_tests(gpu_methods_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
endif()
# GPU vs CPU per method, once the CPU renderer and the comparison library exist.
if(TARGET frep_gpu AND TARGET frep_cpu AND TARGET frep_compare AND TARGET hfc_lower AND TARGET frep_scene)
  add_executable(gpu_cpu_methods_tests gpu_cpu_methods_test.cpp)
  target_link_libraries(gpu_cpu_methods_tests PRIVATE frep_gpu frep_cpu frep_compare hfc_lower
                        frep_scene GTest::gtest_main)
  target_compile_definitions(gpu_cpu_methods_tests PRIVATE
    FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gtest_discover_tests(gpu_cpu_methods_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
endif()
