# tests/robustness: hostile input and hostile environments: output files on a full disk or
# under a signal, scene numbers the renderers cannot handle, option values, input sizes,
# budgets (unit for the libraries, render for the commands end to end).
add_executable(robustness_tests atomic_output_test.cpp crafted_image_test.cpp)
target_link_libraries(robustness_tests PRIVATE frep_image GTest::gtest_main)
gtest_discover_tests(robustness_tests PROPERTIES LABELS unit)

add_executable(robustness_cli_tests cli_robustness_test.cpp)
target_link_libraries(robustness_cli_tests PRIVATE frep_image GTest::gtest_main)
add_dependencies(robustness_cli_tests frep hfc)
target_compile_definitions(robustness_cli_tests PRIVATE
  FREP_BIN="$<TARGET_FILE:frep>" HFC_BIN="$<TARGET_FILE:hfc>"
  FREP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/app/data"
  FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(robustness_cli_tests PROPERTIES LABELS render)

# NaN and inf counted and made 0 the same way on both backends (frep render end to end).
add_executable(non_finite_tests non_finite_test.cpp)
target_link_libraries(non_finite_tests PRIVATE frep_image GTest::gtest_main)
add_dependencies(non_finite_tests frep)
target_compile_definitions(non_finite_tests PRIVATE FREP_BIN="$<TARGET_FILE:frep>"
  FREP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/app/data")
gtest_discover_tests(non_finite_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)
