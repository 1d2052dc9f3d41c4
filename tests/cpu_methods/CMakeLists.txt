# The analytic and interval methods on the CPU renderer: reference-mode (double) analytic
# depths against closed forms, agreement with the reference mode on the benchmark models (also
# once per instruction set of the CPU kernels: the avx2 and generic variants).
add_executable(cpu_methods_tests analytic_depth_test.cpp agreement_test.cpp)
target_link_libraries(cpu_methods_tests PRIVATE frep_cpu hfc_lower frep_render GTest::gtest_main)
target_compile_definitions(cpu_methods_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(cpu_methods_tests PROPERTIES LABELS render)
frep_add_isa_tests(cpu_methods_agreement cpu_methods_tests FILTER "*MethodAgreement*" LABELS render)
