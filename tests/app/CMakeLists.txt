# tests/app: scene files, image files, the layer comparison (unit), and the frep command end
# to end on both backends (render).
add_executable(app_tests scene_file_test.cpp image_io_test.cpp compare_test.cpp
  environment_image_test.cpp)
target_link_libraries(app_tests PRIVATE frep_render frep_image frep_compare GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(app_tests PROPERTIES LABELS unit)

add_executable(app_cli_tests cli_test.cpp)
target_link_libraries(app_cli_tests PRIVATE frep_image GTest::gtest_main)
add_dependencies(app_cli_tests frep hfc)
target_compile_definitions(app_cli_tests PRIVATE
  FREP_BIN="$<TARGET_FILE:frep>" HFC_BIN="$<TARGET_FILE:hfc>"
  FREP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(app_cli_tests PROPERTIES LABELS render)

