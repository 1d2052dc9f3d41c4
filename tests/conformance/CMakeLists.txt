# Conformance with the original HyperFun interpreter (cases in ${FREP_SHARED_DIR}/conformance).
add_executable(conformance_tests conformance_test.cpp)
target_link_libraries(conformance_tests PRIVATE hfc_conform GTest::gtest_main)
target_compile_definitions(conformance_tests PRIVATE FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(conformance_tests PROPERTIES LABELS "conformance")
