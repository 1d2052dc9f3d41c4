# Agreement of batch, point, interval and gradient evaluators on the conformance models.
if(TARGET hfc_batch AND TARGET hfc_eval AND TARGET hfc_lower)
  add_executable(agreement_tests agreement_test.cpp)
  target_link_libraries(agreement_tests PRIVATE hfc_batch hfc_eval hfc_lower GTest::gtest_main)
  target_compile_definitions(agreement_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}"
    FREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(agreement_tests PROPERTIES LABELS conformance)
endif()
