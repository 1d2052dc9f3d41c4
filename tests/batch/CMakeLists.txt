# Batch evaluator tests: batch vs PointEvaluator on hand-built programs (every op, divergent
# control flow, loop cap, ragged n, gradients vs central differences).
if(TARGET hfc_batch AND TARGET hfc_eval)
  file(GLOB batch_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(batch_tests ${batch_test_sources})
  target_link_libraries(batch_tests PRIVATE hfc_batch hfc_eval GTest::gtest_main)
  gtest_discover_tests(batch_tests PROPERTIES LABELS unit)
endif()
