# GPU renderer tests (label render), on llvmpipe here, what only the GPU backend has: contexts,
# the pass chain on a hand-written GLSL sphere, shader error mapping, context paths on a model,
# and a GLFW window smoke test under xvfb-run (the suites every backend runs are in
# tests/renderer).
find_package(glfw3 3.3 REQUIRED)

add_executable(gpu_tests context_test.cpp sphere_render_test.cpp shader_error_test.cpp)
target_link_libraries(gpu_tests PRIVATE frep_gpu GTest::gtest_main)
# Rendering is done by llvmpipe on 2 cores: one test process at a time is plenty.
gtest_discover_tests(gpu_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")

add_executable(gpu_glfw_smoke glfw_smoke.cpp)
target_link_libraries(gpu_glfw_smoke PRIVATE frep_gpu frep_gpu_context glfw)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME gpu_glfw_window_smoke
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:gpu_glfw_smoke>)
  set_tests_properties(gpu_glfw_window_smoke PROPERTIES LABELS render TIMEOUT 60)
endif()

# Compiled models: the compiler front end and the scene files.
add_executable(gpu_model_tests model_render_test.cpp)
target_link_libraries(gpu_model_tests PRIVATE frep_gpu hfc_lower frep_render GTest::gtest_main)
target_compile_definitions(gpu_model_tests PRIVATE
  FREP_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets/models")
gtest_discover_tests(gpu_model_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")
