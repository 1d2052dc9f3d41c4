# Secondary rays on the CPU renderer: known-answer shadow, mirror and glass scenes.
if(NOT TARGET frep_cpu OR NOT TARGET hfc_lower OR NOT TARGET frep_scene)
  return()
endif()
add_executable(cpu_secondary_tests shadow_test.cpp mirror_test.cpp glass_slab_test.cpp
  exit_search_test.cpp)
target_link_libraries(cpu_secondary_tests PRIVATE frep_cpu hfc_lower frep_scene GTest::gtest_main)
target_compile_definitions(cpu_secondary_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(cpu_secondary_tests PROPERTIES LABELS render)
