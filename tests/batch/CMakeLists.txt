# Batch evaluator tests: batch vs PointEvaluator on hand-built programs (every op, divergent
# control flow, loop cap, ragged n, gradients vs central differences).
file(GLOB batch_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(batch_tests ${batch_test_sources})
target_link_libraries(batch_tests PRIVATE hfc_lower hfc_batch hfc_eval hfc_methods GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(batch_tests PROPERTIES LABELS unit)
# The AVX2 and generic interpreters too (the run-time choice takes the widest the CPU has).
frep_add_isa_tests(batch_tests batch_tests FILTER "*" LABELS unit)
