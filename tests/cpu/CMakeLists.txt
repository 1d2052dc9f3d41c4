# CPU renderer tests (frep_cpu): hand-built spheres, packet widths, Embree errors.
if(NOT TARGET frep_cpu)
  return()
endif()
find_package(embree 3 REQUIRED)
add_executable(cpu_tests
  packet_width_test.cpp
  sphere_render_test.cpp)
target_link_libraries(cpu_tests PRIVATE frep_cpu hfc_batch hfc_eval embree GTest::gtest_main)
gtest_discover_tests(cpu_tests PROPERTIES LABELS "unit;render")
