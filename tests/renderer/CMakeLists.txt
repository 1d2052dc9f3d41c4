# Known-answer suites written once over frep::Renderer and run on every backend (backend.cpp):
# Backends/<Suite>.<Test>/cpu and /gpu. The GPU instances skip only where no GL context can be
# made; llvmpipe renders them here on 2 cores. frep_test_backends is the backend list for the
# other tests that need one (the GPU-against-CPU comparisons).
add_library(frep_test_backends STATIC backend.cpp)
target_link_libraries(frep_test_backends PUBLIC frep_cpu frep_gpu GTest::gtest)

add_executable(renderer_tests
  analytic_depth_test.cpp
  glass_slab_test.cpp
  mirror_test.cpp
  model_render_test.cpp
  refraction_chain_test.cpp
  shadow_test.cpp
  sphere_render_test.cpp
  thin_shell_test.cpp)
target_link_libraries(renderer_tests PRIVATE frep_test_backends hfc_lower hfc_methods frep_image
                      frep_render GTest::gtest_main)
target_compile_definitions(renderer_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(renderer_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2"
                     DISCOVERY_TIMEOUT 60)
