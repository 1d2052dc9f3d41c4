# Unit tests of the CPU evaluators (point, interval, gradient) on hand-built IR.
add_executable(eval_tests point_evaluator_test.cpp gradient_evaluator_test.cpp
  interval_evaluator_test.cpp interval_rfunction_test.cpp op_coverage_test.cpp)
target_link_libraries(eval_tests PRIVATE hfc_eval GTest::gtest_main)
gtest_discover_tests(eval_tests PROPERTIES LABELS unit)

# Agreement on the real conformance models, through the compiler front end.
add_executable(eval_model_tests model_agreement_test.cpp)
target_link_libraries(eval_model_tests PRIVATE hfc_lower hfc_passes hfc_eval GTest::gtest_main)
target_compile_definitions(eval_model_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}"
                          FREP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(eval_model_tests PROPERTIES LABELS conformance)
