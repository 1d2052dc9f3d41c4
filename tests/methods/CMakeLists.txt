# Unit tests of the ray methods (solvers, analytic recognition and hits).
add_executable(methods_tests solvers_test.cpp analytic_test.cpp interval_ray_test.cpp)
target_link_libraries(methods_tests PRIVATE hfc_methods GTest::gtest_main)
gtest_discover_tests(methods_tests PROPERTIES LABELS unit)
