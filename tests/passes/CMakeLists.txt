# Unit tests of the IR passes: semantics unchanged (point evaluator before/after on random
# points) and the expected shrinkage, on hand-built and randomly generated programs.
add_executable(passes_tests passes_test.cpp random_program_test.cpp)
target_include_directories(passes_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../eval)
target_link_libraries(passes_tests PRIVATE hfc_passes hfc_eval GTest::gtest_main)
gtest_discover_tests(passes_tests PROPERTIES LABELS unit)
