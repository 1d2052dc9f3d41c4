# Front-end and lowering tests: lexer, parser (no library needed), lowering/semantics and the
# robustness (mutation) test.
add_executable(front_tests lexer_test.cpp parser_test.cpp)
target_link_libraries(front_tests PRIVATE hfc_front GTest::gtest_main)
gtest_discover_tests(front_tests PROPERTIES LABELS "unit;lang")

add_executable(lower_tests lower_test.cpp robustness_test.cpp vm_front_test.cpp)
target_link_libraries(lower_tests PRIVATE hfc_lower hfc_eval GTest::gtest_main)
target_compile_definitions(lower_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(lower_tests PROPERTIES LABELS "unit;lang")

# libFuzzer target for the front end (optional): only with clang and -DHFC_FUZZ=ON.
if(HFC_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_executable(fuzz_front fuzz_front.cpp)
  # Add -fsanitize=address (and fuzzer-no-link for the libraries) through CMAKE_CXX_FLAGS when
  # the clang runtime for it is installed.
  target_compile_options(fuzz_front PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_front PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_front PRIVATE hfc_lower)
endif()
