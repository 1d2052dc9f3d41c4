# Batch evaluator tests: batch vs PointEvaluator on hand-built programs (every op, divergent
# control flow, loop cap, ragged n, gradients vs central differences).
if(TARGET hfc_batch AND TARGET hfc_eval)
  file(GLOB batch_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(batch_tests ${batch_test_sources})
  target_link_libraries(batch_tests PRIVATE hfc_batch hfc_eval GTest::gtest_main)
  gtest_discover_tests(batch_tests PROPERTIES LABELS unit)
endif()
# The AVX2 and generic interpreters too (the run-time choice takes the widest the CPU has).
if(TARGET batch_tests)
  foreach(isa avx2 generic)
    add_test(NAME batch_tests_${isa} COMMAND batch_tests)
    set_tests_properties(batch_tests_${isa} PROPERTIES ENVIRONMENT FREP_BATCH_ISA=${isa} LABELS unit)
  endforeach()
endif()
