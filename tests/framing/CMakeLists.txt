# Auto-framing: every conformance model with a surface in its box, rendered bare on the CPU
# backend, fills a good part of the image (cases read from ${FREP_SHARED_DIR}; skipped without).
add_executable(framing_tests auto_frame_test.cpp)
target_link_libraries(framing_tests PRIVATE frep_render frep_cpu hfc_lower GTest::gtest_main)
target_compile_definitions(framing_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}"
  FREP_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
gtest_discover_tests(framing_tests PROPERTIES LABELS render)
