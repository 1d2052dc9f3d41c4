# Tests of the hfLib function table: each family's IR builder evaluated by the strict point
# evaluator against an independent transcription of the hflib.md formulas.
add_executable(lib_tests
  table_test.cpp primitives_test.cpp distance_test.cpp operations_test.cpp
  space_maps_test.cpp skeletal_test.cpp convolution_test.cpp noise_test.cpp
  attributes_test.cpp bezier_test.cpp convolution_shapes_test.cpp perlin_test.cpp
  colour_maps_test.cpp sardf_test.cpp conv_arc_test.cpp)
target_link_libraries(lib_tests PRIVATE hfc_lib hfc_eval GTest::gtest_main)
gtest_discover_tests(lib_tests PROPERTIES LABELS unit)

# The same functions through the real compiler.
add_executable(lib_compile_tests lib_compile_test.cpp)
target_link_libraries(lib_compile_tests PRIVATE hfc_lower hfc_eval GTest::gtest_main)
gtest_discover_tests(lib_compile_tests PROPERTIES LABELS lang)
