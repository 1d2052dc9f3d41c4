# GLSL emitter tests: golden snapshots (label golden), the emitted code compiled and run in a
# headless GL 4.5 context against the CPU evaluator, and the shader-log line map (label unit).
# FREP_UPDATE_GOLDEN=1 in the environment rewrites the golden files instead of comparing.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL COMPONENTS OpenGL EGL)

add_library(glsl_test_support STATIC test_programs.cpp)
target_link_libraries(glsl_test_support PUBLIC hfc_ir)

set(glsl_compile_lib "")
if(TARGET hfc_lower)
  set(glsl_compile_lib hfc_lower)
endif()

add_executable(glsl_golden_tests glsl_golden_test.cpp)
target_link_libraries(glsl_golden_tests PRIVATE glsl_test_support hfc_glsl ${glsl_compile_lib}
                      GTest::gtest_main)
target_compile_definitions(glsl_golden_tests PRIVATE
  FREP_GLSL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FREP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.."
  $<$<BOOL:${glsl_compile_lib}>:FREP_HAVE_COMPILE=1>)
gtest_discover_tests(glsl_golden_tests PROPERTIES LABELS golden)

add_executable(glsl_log_map_tests glsl_log_map_test.cpp)
target_link_libraries(glsl_log_map_tests PRIVATE glsl_test_support hfc_glsl GTest::gtest_main)
gtest_discover_tests(glsl_log_map_tests PROPERTIES LABELS unit)

if(TARGET OpenGL::OpenGL AND TARGET OpenGL::EGL AND TARGET hfc_eval)
  add_executable(glsl_gl_tests glsl_gl_test.cpp gl_harness.cpp)
  target_link_libraries(glsl_gl_tests PRIVATE glsl_test_support hfc_glsl hfc_eval
                        ${glsl_compile_lib} OpenGL::OpenGL OpenGL::EGL GTest::gtest_main)
  target_compile_definitions(glsl_gl_tests PRIVATE
    FREP_SHARED_DIR="${FREP_SHARED_DIR}"
    FREP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.."
    $<$<BOOL:${glsl_compile_lib}>:FREP_HAVE_COMPILE=1>)
  gtest_discover_tests(glsl_gl_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

  if(glsl_compile_lib)
    add_executable(glsl_conformance_tests glsl_conformance_test.cpp gl_harness.cpp)
    target_link_libraries(glsl_conformance_tests PRIVATE hfc_glsl hfc_eval hfc_lower
                          OpenGL::OpenGL OpenGL::EGL GTest::gtest_main)
    target_compile_definitions(glsl_conformance_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}")
    gtest_discover_tests(glsl_conformance_tests PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
  endif()
endif()
