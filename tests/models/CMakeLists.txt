# Tests of the models in assets/models: the Virtual Shikki model against an independent
# transcription of its formulas, and every model compiling with a sensible inside share.
add_executable(model_tests shikki_test.cpp models_test.cpp)
target_link_libraries(model_tests PRIVATE hfc_lower hfc_eval GTest::gtest_main)
target_compile_definitions(model_tests PRIVATE FREP_MODELS_DIR="${CMAKE_SOURCE_DIR}/assets/models")
gtest_discover_tests(model_tests PROPERTIES LABELS golden)
