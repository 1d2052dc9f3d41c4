# Crop windows on every backend: windows of one image rendered apart and put together equal
# the whole render, every layer, bit for bit; GPU tiles (adaptive, fixed, none) the same.
add_executable(crop_tests crop_stitch_test.cpp gpu_tiles_test.cpp)
target_link_libraries(crop_tests PRIVATE frep_test_backends hfc_lower hfc_methods frep_render
                      GTest::gtest_main)
target_compile_definitions(crop_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(crop_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2"
                     DISCOVERY_TIMEOUT 60)
