# GLSL emitter tests: golden snapshots (label golden), the emitted code compiled and run in a
# headless GL 4.5 context against the CPU evaluator, and the shader-log line map (label unit).
# FREP_UPDATE_GOLDEN=1 in the environment rewrites the golden files instead of comparing.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(glsl_test_support STATIC test_programs.cpp)
target_link_libraries(glsl_test_support PUBLIC hfc_ir)

add_executable(glsl_golden_tests glsl_golden_test.cpp)
target_link_libraries(glsl_golden_tests PRIVATE glsl_test_support hfc_glsl hfc_lower
                      GTest::gtest_main)
target_compile_definitions(glsl_golden_tests PRIVATE
  FREP_GLSL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FREP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(glsl_golden_tests PROPERTIES LABELS golden)

add_executable(glsl_log_map_tests glsl_log_map_test.cpp)
target_link_libraries(glsl_log_map_tests PRIVATE glsl_test_support hfc_glsl GTest::gtest_main)
gtest_discover_tests(glsl_log_map_tests PROPERTIES LABELS unit)

add_executable(glsl_gl_tests glsl_gl_test.cpp gl_harness.cpp)
target_link_libraries(glsl_gl_tests PRIVATE glsl_test_support hfc_glsl hfc_eval hfc_lower
                      OpenGL::OpenGL OpenGL::EGL GTest::gtest_main)
target_compile_definitions(glsl_gl_tests PRIVATE
  FREP_SHARED_DIR="${FREP_SHARED_DIR}"
  FREP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(glsl_gl_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(glsl_conformance_tests glsl_conformance_test.cpp gl_harness.cpp)
target_link_libraries(glsl_conformance_tests PRIVATE hfc_glsl hfc_eval hfc_lower
                      OpenGL::OpenGL OpenGL::EGL GTest::gtest_main)
target_compile_definitions(glsl_conformance_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(glsl_conformance_tests PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
