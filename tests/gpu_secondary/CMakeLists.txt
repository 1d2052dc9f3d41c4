# Secondary rays on the GPU: known-answer scenes (a sphere's shadow on a plane, a
# mirror sphere showing the environment, a glass slab displacing what lies behind it by Snell's
# law), each checked pixel by pixel against the closed-form geometry and frep/scene's shading.
if(TARGET frep_gpu AND TARGET hfc_lower AND TARGET frep_scene)
  add_executable(gpu_secondary_tests secondary_known_answer_test.cpp)
  target_link_libraries(gpu_secondary_tests PRIVATE frep_gpu hfc_lower frep_image frep_scene
                        GTest::gtest_main)
  target_compile_definitions(gpu_secondary_tests PRIVATE
    FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gtest_discover_tests(gpu_secondary_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
endif()
# GPU vs CPU with secondary rays on the benchmark models, and the refraction chain (depth 2)
# against its closed form on both backends.
if(TARGET frep_gpu AND TARGET frep_cpu AND TARGET frep_compare AND TARGET hfc_lower AND TARGET frep_scene)
  add_executable(gpu_cpu_secondary_tests gpu_cpu_secondary_test.cpp refraction_chain_test.cpp)
  target_link_libraries(gpu_cpu_secondary_tests PRIVATE frep_gpu frep_cpu frep_compare hfc_lower
                        frep_scene GTest::gtest_main)
  target_compile_definitions(gpu_cpu_secondary_tests PRIVATE
    FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gtest_discover_tests(gpu_cpu_secondary_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
endif()
