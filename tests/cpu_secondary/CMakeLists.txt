# Secondary rays on the CPU renderer, what only it can check: every method's exit search
# against the reference mode (the shadow, mirror and glass known answers every backend runs
# are in tests/renderer).
add_executable(cpu_secondary_tests exit_search_test.cpp)
target_link_libraries(cpu_secondary_tests PRIVATE frep_cpu hfc_lower frep_render GTest::gtest_main)
target_compile_definitions(cpu_secondary_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(cpu_secondary_tests PROPERTIES LABELS render)
