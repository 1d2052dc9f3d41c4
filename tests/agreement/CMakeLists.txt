# Agreement of batch, point, interval and gradient evaluators on the conformance models.
add_executable(agreement_tests agreement_test.cpp)
target_link_libraries(agreement_tests PRIVATE hfc_batch hfc_eval hfc_lower GTest::gtest_main)
target_compile_definitions(agreement_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}"
  FREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(agreement_tests PROPERTIES LABELS conformance)
