# Unit tests of the ray methods (solvers, analytic recognition and hits, interval bisection,
# method choice on real models).
add_executable(methods_tests solvers_test.cpp analytic_test.cpp interval_ray_test.cpp)
target_link_libraries(methods_tests PRIVATE hfc_methods GTest::gtest_main)
gtest_discover_tests(methods_tests PROPERTIES LABELS unit)

add_executable(methods_model_tests analytic_models_test.cpp analytic_packet_test.cpp)
target_link_libraries(methods_model_tests PRIVATE hfc_methods hfc_lower hfc_eval GTest::gtest_main)
target_compile_definitions(methods_model_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(methods_model_tests PROPERTIES LABELS unit)

add_executable(sign_grid_tests sign_grid_test.cpp)
target_link_libraries(sign_grid_tests PRIVATE hfc_methods hfc_lower hfc_eval hfc_batch frep_render
  GTest::gtest_main)
target_compile_definitions(sign_grid_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(sign_grid_tests PROPERTIES LABELS unit)

add_executable(cell_tapes_tests cell_tapes_test.cpp)
target_link_libraries(cell_tapes_tests PRIVATE hfc_methods hfc_lower hfc_eval hfc_batch
  GTest::gtest_main)
frep_headers(cell_tapes_tests bench/eval/random_model.h)
target_compile_definitions(cell_tapes_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(cell_tapes_tests PROPERTIES LABELS unit)
