# The analytic and interval methods on the CPU renderer: closed-form depths,
# the thin shell, agreement with the reference mode on the benchmark models.
if(NOT TARGET frep_cpu OR NOT TARGET hfc_lower OR NOT TARGET frep_scene)
  return()
endif()
add_executable(cpu_methods_tests analytic_depth_test.cpp thin_shell_test.cpp agreement_test.cpp)
target_link_libraries(cpu_methods_tests PRIVATE frep_cpu hfc_lower frep_scene GTest::gtest_main)
target_compile_definitions(cpu_methods_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(cpu_methods_tests PROPERTIES LABELS render)
